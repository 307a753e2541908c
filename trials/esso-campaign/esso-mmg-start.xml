<?xml version="1.0" encoding="UTF-8"?>
<!-- Esso Osaka 3 m model: its particulars only and an empty standard MMG set (model="mmg"), the start
     of the SYNTHETIC campaign of trials/esso-campaign (README.md there). `shipfit fill` estimates every
     MMG coefficient from these particulars (docs/filling.md, "MMG sets"): the result,
     esso-mmg-filled.xml, is a model of a DIFFERENT structure than the harbour model that made the
     records (coefficients/esso-osaka.xml, docs/harbour.md). Written by trials/esso-campaign/regenerate.sh. -->
<shipfit_database version="1">
  <ship id="esso-osaka-3m-mmg" name="Esso Osaka 3 m free-running model, particulars only (standard MMG start)">
    <source>Particulars as coefficients/esso-osaka.xml (Miyauchi et al. 2022, mmg-1p1r-simulator principal_particulars.csv; CC BY-NC 4.0 data). CB = displacement / (L B T) = 0.2450911014 / (3.0 x 0.48925 x 0.20114); H_R = sqrt(A_R Lambda) = sqrt(0.01063 x 1.539); k_zz left to the MMG default 0.25 L. The propeller's blade-area ratio and blade number are not given (fill assumes them).</source>
    <particulars>
      <particular name="L" value="3.0" unit="m"/>
      <particular name="B" value="0.48925" unit="m"/>
      <particular name="T" value="0.20114" unit="m"/>
      <particular name="displacement" value="0.2450911014" unit="m^3"/>
      <particular name="CB" value="0.830189" unit="-"/>
      <particular name="xG" value="0.09357" unit="m"/>
      <particular name="U0" value="0.3163" unit="m/s"/>
      <particular name="rho" value="998" unit="kg/m^3"/>
      <particular name="D_P" value="0.084" unit="m"/>
      <particular name="P_D" value="0.7151" unit="-"/>
      <particular name="H_R" value="0.127905" unit="m"/>
      <particular name="A_R" value="0.01063" unit="m^2"/>
      <particular name="rudder_aspect_ratio" value="1.539" unit="-"/>
      <particular name="rudder_max_deg" value="35" unit="deg"/>
      <particular name="rudder_rate_max_degps" value="20" unit="deg/s"/>
      <particular name="rudder_time_constant" value="0" unit="s"/>
      <particular name="rho_air" value="1.225" unit="kg/m^3"/>
      <particular name="A_T" value="0.13544" unit="m^2"/>
      <particular name="A_L" value="0.52038" unit="m^2"/>
    </particulars>
    <coefficient_set name="filled" model="mmg"/>
  </ship>
</shipfit_database>
