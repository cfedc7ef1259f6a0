<?xml version="1.0"?>
<!-- aerie: electric motor of the Sig Rascal 110 (about 2.96 hp at full throttle).
     Shaft power is proportional to the throttle; an electric motor burns no fuel. -->
<electric_engine name="rascal-electric-motor">
  <power unit="WATTS"> 2207.27 </power>
</electric_engine>
