<function name="aero/coefficient/CD0">
    <description>Drag_at_zero_lift</description>
    <product>
        <property>aero/qbar-psf</property>
        <property>metrics/Sw-sqft</property>
          <table>
              <independentVar>aero/alpha-rad</independentVar>
              <tableData>
                  -1.5700	1.5000
                  -0.2600	0.0560
                  0.0000	0.0280
                  0.2600	0.0560
                  1.5700	1.5000
              </tableData>
          </table>
    </product>
</function>
