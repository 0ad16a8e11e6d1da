<?xml version="1.0" encoding="UTF-8" ?>
<!-- Where OpenSim files put function elements; read by function_xml_test.cpp.
     Each case element is one parent; the expected value at q = 0.5 is in
     its "expect" attribute. -->
<Layouts>
	<!-- 3.x TransformAxis: the function is wrapped in <function>. -->
	<TransformAxis name="axis_3x" expect="0.25">
		<function>
			<LinearFunction>
				<coefficients> 0.5 0</coefficients>
			</LinearFunction>
		</function>
		<coordinates>knee_angle_r</coordinates>
		<axis>0 0 1</axis>
	</TransformAxis>
	<!-- 4.x TransformAxis: the function element carries name="function". -->
	<TransformAxis name="axis_4x" expect="1.5">
		<coordinates>knee_angle_r</coordinates>
		<axis>0 0 1</axis>
		<LinearFunction name="function">
			<coefficients> 1 1</coefficients>
		</LinearFunction>
	</TransformAxis>
	<!-- 4.x leg6dof9musc: MultiplierFunction named "function", its own
	     function wrapped in <function>. -->
	<TransformAxis name="multiplier_wrapped" expect="-1">
		<coordinates>knee_angle_r</coordinates>
		<MultiplierFunction name="function">
			<function>
				<LinearFunction>
					<coefficients> 2 0</coefficients>
				</LinearFunction>
			</function>
			<scale>-1</scale>
		</MultiplierFunction>
	</TransformAxis>
	<!-- MultiplierFunction whose function is a direct, unnamed child. -->
	<TransformAxis name="multiplier_direct" expect="3">
		<coordinates>knee_angle_r</coordinates>
		<MultiplierFunction name="function">
			<scale>2</scale>
			<Constant>
				<value>1.5</value>
			</Constant>
		</MultiplierFunction>
	</TransformAxis>
	<!-- MultiplierFunction whose function is a direct child named "function". -->
	<TransformAxis name="multiplier_named" expect="0.75">
		<coordinates>knee_angle_r</coordinates>
		<MultiplierFunction name="function">
			<PolynomialFunction name="function">
				<coefficients>3 0 0</coefficients>
			</PolynomialFunction>
		</MultiplierFunction>
	</TransformAxis>
	<!-- leg39 4.0: coupler functions keep their wrapper. -->
	<CoordinateCouplerConstraint name="coupler_wrapped" expect="0.5">
		<coupled_coordinates_function>
			<SimmSpline>
				<x> 0 1 2</x>
				<y> 0 1 2</y>
			</SimmSpline>
		</coupled_coordinates_function>
		<independent_coordinate_names>knee_angle_r</independent_coordinate_names>
	</CoordinateCouplerConstraint>
	<!-- A 4.x-style coupler: the function carries the property name. -->
	<CoordinateCouplerConstraint name="coupler_named" expect="1">
		<PiecewiseLinearFunction name="coupled_coordinates_function">
			<x> 0 1</x>
			<y> 0 2</y>
		</PiecewiseLinearFunction>
	</CoordinateCouplerConstraint>
	<!-- 3.x MovingPathPoint: each location function in its own wrapper. -->
	<MovingPathPoint name="moving_3x">
		<location> 0 0 0</location>
		<x_location>
			<SimmSpline>
				<x> 0 1</x>
				<y> 0 4</y>
			</SimmSpline>
		</x_location>
		<x_coordinate>knee_angle_r</x_coordinate>
		<y_location>
			<NaturalCubicSpline>
				<x> 0 1</x>
				<y> 1 1</y>
			</NaturalCubicSpline>
		</y_location>
		<y_coordinate>knee_angle_r</y_coordinate>
	</MovingPathPoint>
	<!-- 4.x MovingPathPoint: functions named after their property; no z. -->
	<MovingPathPoint name="moving_4x">
		<SimmSpline name="x_location">
			<x> 0 1</x>
			<y> 0 6</y>
		</SimmSpline>
		<SimmSpline name="y_location">
			<x> 0 1</x>
			<y> 0 8</y>
		</SimmSpline>
		<socket_x_coordinate>/jointset/knee_r/knee_angle_r</socket_x_coordinate>
	</MovingPathPoint>
	<!-- No function at all. -->
	<TransformAxis name="axis_missing">
		<coordinates></coordinates>
		<axis>1 0 0</axis>
	</TransformAxis>
	<!-- An OpenSim function type Kinesim does not read, in the 4.x place. -->
	<TransformAxis name="axis_unsupported">
		<coordinates>knee_angle_r</coordinates>
		<ExpressionBasedFunction name="function">
			<expression>2*x</expression>
		</ExpressionBasedFunction>
	</TransformAxis>
</Layouts>
