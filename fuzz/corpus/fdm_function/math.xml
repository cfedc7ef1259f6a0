<function><sum><mod><p>a</p><p>b</p></mod><quotient><v>1</v><p>c</p></quotient><pow><p>d</p><v>0.5</v></pow>
<log2><p>e</p></log2><atan2><p>f</p><p>g</p></atan2><fraction><p>h</p></fraction><integer><p>h</p></integer>
<min><p>a</p><p>b</p></min><max><p>a</p><p>b</p></max><avg><p>a</p><p>b</p></avg><sqrt><p>a</p></sqrt><urandom/></sum></function>
