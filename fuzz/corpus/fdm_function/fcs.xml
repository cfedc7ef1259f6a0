<system name="s"><property value="1">fcs/k</property>
<channel name="c" execrate="2">
<summer name="sum"><input>fcs/a</input><input>-fcs/b</input><bias>0.1</bias><clipto type="cyclic"><min>-1</min><max>fcs/k</max></clipto></summer>
<lag_filter name="lag"><input>fcs/sum</input><c1>fcs/k</c1></lag_filter>
<second_order_filter name="so"><input>fcs/sum</input><c1>1</c1><c2>2</c2><c3>3</c3><c4>4</c4><c5>5</c5><c6>6</c6></second_order_filter>
<actuator name="act"><input>fcs/lag</input><lag>10</lag><rate_limit>1</rate_limit><hysteresis_width>0.1</hysteresis_width><bias>0.01</bias><clipto><min>-0.5</min><max>0.5</max></clipto></actuator>
<kinematic name="kin"><input>fcs/a</input><traverse><setting><position>0</position><time>0</time></setting><setting><position>10</position><time>1</time></setting></traverse></kinematic>
<pid name="pid"><input>fcs/a</input><kp>1</kp><ki type="ab3">1</ki><kd>0.1</kd><trigger>fcs/t</trigger></pid>
<switch name="sw"><default value="0"/><test logic="OR" value="-fcs/a">fcs/a gt 0.5
<test>fcs/b le fcs/a</test></test></switch>
<scheduled_gain name="sg"><input>fcs/a</input><table><independentVar>fcs/b</independentVar><tableData>0 1
1 2</tableData></table></scheduled_gain>
<deadband name="db"><input>fcs/a</input><width>fcs/k</width></deadband>
<fcs_function name="ff"><function><product><p>fcs/a</p><p>fcs/b</p></product></function></fcs_function>
</channel></system>
