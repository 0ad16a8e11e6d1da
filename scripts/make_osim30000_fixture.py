#!/usr/bin/env python3
"""Writes tests/data/model/leg39_30000.osim: leg39 in the OpenSimDocument 30000
layout (ground as a body, each joint inside its child body with parent_body and
location/orientation pairs, CoordinateSet, <function> wrappers, <body> on
markers and path points, isDisabled, min/max_control 0/1), made from the 40000
file so the two can be compared. Standard library only; deterministic."""
import os
import sys
import xml.etree.ElementTree as ET

here = os.path.dirname(os.path.abspath(__file__))
src = os.path.join(here, '..', 'models', 'leg39', 'leg39.osim')
dst = os.path.join(here, '..', 'tests', 'data', 'model', 'leg39_30000.osim')

tree = ET.parse(src)
model = tree.getroot().find('Model')

def text(e, tag, default=''):
    c = e.find(tag)
    return c.text.strip() if c is not None and c.text else default

def sub(parent, tag, value=None, **attrs):
    e = ET.SubElement(parent, tag, attrs)
    if value is not None:
        e.text = value
    return e

def strip_socket(path):
    return path.rstrip('/').split('/')[-1]

out_root = ET.Element('OpenSimDocument', {'Version': '30000'})
out = sub(out_root, 'Model', name=model.get('name'))
for tag in ['credits', 'publications', 'length_units', 'force_units', 'gravity']:
    if model.find(tag) is not None:
        sub(out, tag, text(model, tag))

# Joint frames by joint: parent body + offset, child body + offset.
frames = {}
joints = {}
for j in model.find('JointSet/objects'):
    fr = {}
    for f in j.find('frames'):
        fr[f.get('name')] = (strip_socket(text(f, 'socket_parent')), text(f, 'translation'),
                             text(f, 'orientation'))
    parent = fr[strip_socket(text(j, 'socket_parent_frame'))]
    child = fr[strip_socket(text(j, 'socket_child_frame'))]
    joints[child[0]] = (j, parent, child)

bodyset = sub(out, 'BodySet', name='')
objs = sub(bodyset, 'objects')
g = sub(objs, 'Body', name='ground')
sub(g, 'mass', '0')
sub(g, 'mass_center', '0 0 0')
for tag in ['inertia_xx', 'inertia_yy', 'inertia_zz', 'inertia_xy', 'inertia_xz', 'inertia_yz']:
    sub(g, tag, '0')
for b in model.find('BodySet/objects'):
    nb = sub(objs, 'Body', name=b.get('name'))
    sub(nb, 'mass', text(b, 'mass'))
    sub(nb, 'mass_center', text(b, 'mass_center'))
    inertia = text(b, 'inertia').split()
    for tag, v in zip(['inertia_xx', 'inertia_yy', 'inertia_zz', 'inertia_xy', 'inertia_xz',
                       'inertia_yz'], inertia):
        sub(nb, tag, v)
    j, parent, child = joints[b.get('name')]
    jw = sub(nb, 'Joint')
    cj = sub(jw, j.tag, name=j.get('name'))
    sub(cj, 'parent_body', parent[0])
    sub(cj, 'location_in_parent', parent[1])
    sub(cj, 'orientation_in_parent', parent[2])
    sub(cj, 'location', child[1])
    sub(cj, 'orientation', child[2])
    cs = sub(cj, 'CoordinateSet', name='')
    co = sub(cs, 'objects')
    for c in j.find('coordinates'):
        nc = sub(co, 'Coordinate', name=c.get('name'))
        sub(nc, 'motion_type', 'rotational')
        for tag in ['default_value', 'default_speed_value', 'range', 'clamped', 'locked']:
            if c.find(tag) is not None:
                sub(nc, tag, text(c, tag))
    sub(cj, 'reverse', 'false')
    st = sub(cj, 'SpatialTransform', name='')
    for ax in j.find('SpatialTransform'):
        na = sub(st, 'TransformAxis', name=ax.get('name'))
        sub(na, 'function_placeholder')
        na.remove(na.find('function_placeholder'))
        wrapper = sub(na, 'function')
        fn = [x for x in ax if x.tag not in ('coordinates', 'axis')][0]
        copy = ET.SubElement(wrapper, fn.tag)
        for x in fn:
            copy.append(x)
        sub(na, 'coordinates', text(ax, 'coordinates'))
        sub(na, 'axis', text(ax, 'axis'))

cs = sub(out, 'ConstraintSet', name='')
co = sub(cs, 'objects')
for k in model.find('ConstraintSet/objects'):
    nk = sub(co, k.tag, name=k.get('name'))
    sub(nk, 'isDisabled', 'false')
    w = sub(nk, 'coupled_coordinates_function')
    for x in k.find('coupled_coordinates_function'):
        w.append(x)
    for tag in ['independent_coordinate_names', 'dependent_coordinate_name', 'scale_factor']:
        if k.find(tag) is not None:
            sub(nk, tag, text(k, tag))

fs = sub(out, 'ForceSet', name='')
fo = sub(fs, 'objects')
for m in model.find('ForceSet/objects'):
    nm = sub(fo, m.tag, name=m.get('name'))
    sub(nm, 'isDisabled', 'false')
    sub(nm, 'min_control', '0')
    sub(nm, 'max_control', '1')
    gp = sub(nm, 'GeometryPath')
    pps = sub(gp, 'PathPointSet')
    ppo = sub(pps, 'objects')
    for p in m.find('GeometryPath/PathPointSet/objects'):
        npnt = sub(ppo, p.tag, name=p.get('name'))
        if p.find('location') is not None:
            sub(npnt, 'location', text(p, 'location'))
        sub(npnt, 'body', strip_socket(text(p, 'socket_parent_frame')))
        if p.tag == 'ConditionalPathPoint':
            sub(npnt, 'range', text(p, 'range'))
            sub(npnt, 'coordinate', strip_socket(text(p, 'socket_coordinate')))
        if p.tag == 'MovingPathPoint':
            for axis in 'xyz':
                loc = sub(npnt, axis + '_location')
                for x in p.find(axis + '_location'):
                    loc.append(x)
                sub(npnt, axis + '_coordinate', strip_socket(text(p, 'socket_%s_coordinate' % axis)))
    for x in m:
        if x.tag not in ('GeometryPath', 'appliesForce', 'min_control', 'max_control'):
            nm.append(x)

ms = sub(out, 'MarkerSet', name='')
mo = sub(ms, 'objects')
for mk in model.find('MarkerSet/objects'):
    nmk = sub(mo, 'Marker', name=mk.get('name'))
    sub(nmk, 'body', strip_socket(text(mk, 'socket_parent_frame')))
    sub(nmk, 'location', text(mk, 'location'))
    sub(nmk, 'fixed', text(mk, 'fixed', 'false'))

ET.indent(out_root, '\t')
data = ET.tostring(out_root, encoding='unicode')
with open(dst, 'w', newline='\n') as f:
    f.write('<?xml version="1.0" encoding="UTF-8" ?>\n')
    f.write('<!-- leg39 in the OpenSimDocument 30000 layout, generated from models/leg39/leg39.osim\n'
            '     by scripts/make_osim30000_fixture.py (credits as in that file). -->\n')
    f.write(data + '\n')
print('wrote', os.path.relpath(dst))
