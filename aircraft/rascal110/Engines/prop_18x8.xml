<?xml version="1.0"?>
<!-- aerie: 18x8 two-blade fixed-pitch propeller of the Sig Rascal 110.
     Thrust and power coefficients against the advance ratio J = V / (n D). -->
<propeller name="prop-18x8">
  <ixx unit="SLUG*FT2"> 0.00085 </ixx>
  <diameter unit="IN"> 18 </diameter>
  <numblades> 2 </numblades>
  <minpitch> 30 </minpitch>
  <maxpitch> 30 </maxpitch>

  <table name="C_THRUST" type="internal">
    <tableData>
      0.0   0.0776
      0.1   0.0744
      0.2   0.0712
      0.3   0.0655
      0.4   0.0588
      0.5   0.0518
      0.6   0.0419
      0.7   0.0318
      0.8   0.0172
      1.0  -0.0058
      1.4  -0.0549
    </tableData>
  </table>

  <table name="C_POWER" type="internal">
    <tableData>
      0.0   0.0902
      0.1   0.0893
      0.2   0.0880
      0.3   0.0860
      0.4   0.0810
      0.5   0.0742
      0.6   0.0681
      0.7   0.0572
      0.8   0.0467
      1.0   0.0167
      1.4  -0.0803
    </tableData>
  </table>
</propeller>
