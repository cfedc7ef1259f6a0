<table name="t3"><independentVar lookup="row">r</independentVar><independentVar lookup="column">c</independentVar>
<independentVar lookup="table">p</independentVar>
<tableData breakPoint="0">
    0 1
  0 0 1
  1 2 3
</tableData>
<tableData breakPoint="10">
    0 2
  0 10 30
  2 20 40
</tableData></table>
