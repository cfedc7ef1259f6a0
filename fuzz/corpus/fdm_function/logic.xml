<function name="x/#/y"><ifthen><and><gt><p>a</p><v>0</v></gt><not><p>b</p></not></and>
<switch><p>i</p><v>1</v><pi/><sum><v>1</v><v>2</v></sum></switch>
<interpolate1d><p>-x</p><v>0</v><v>0</v><v>1</v><v>2</v><v>3</v><v>4</v></interpolate1d></ifthen></function>
