// Reading functions from OpenSim XML.
#pragma once

#include "core/functions/function.h"
#include "core/io/xml.h"

namespace kinesim {

// True if the element name is a function type we read.
bool isFunctionElement(const char* name);

// Reads a function element (<SimmSpline>, <LinearFunction>, ...). Throws
// kinesim::Error naming the element and line if it is malformed (unequal x and
// y sizes, non-increasing x, unknown type, ...).
FunctionPtr readFunction(const xml::Document& d, const tinyxml2::XMLElement* e);

// Finds the function element of property `propertyName` ("function",
// "coupled_coordinates_function", "x_location", ...) inside `parent`, trying
// in turn:
//  1. the 3.x layout, also kept by some 4.x properties: the first element
//     inside a <propertyName> wrapper (<function><LinearFunction/></function>,
//     <x_location><SimmSpline/></x_location>);
//  2. the 4.x layout: a child with name="propertyName", whatever its type (so
//     an unsupported type is reported by readFunction, not defaulted);
//  3. the first unnamed function element directly inside the parent
//     (<MultiplierFunction><Constant/></MultiplierFunction>). A function named
//     for another property is never taken.
// Returns null if there is none (the caller applies OpenSim's default).
const tinyxml2::XMLElement* findFunctionElement(const tinyxml2::XMLElement* parent,
                                                const char* propertyName);

}  // namespace kinesim
