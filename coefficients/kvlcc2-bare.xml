<?xml version="1.0" encoding="UTF-8"?>
<!-- KVLCC2 7 m model (SIMMAN benchmark tanker) with its particulars only and an empty MMG set, for
     `shipfit fill` (docs/filling.md, "MMG sets", gives the commands): the set's family
     (model="mmg") makes fill use method mmg, which estimates every MMG coefficient from the
     particulars; simulate the result with self-propelled revolutions. coefficients/kvlcc2.xml holds
     the published set of the same model (Yasukawa & Yoshimura 2015) for comparison. -->
<shipfit_database version="1">
  <ship id="kvlcc2-7m-bare" name="KVLCC2 7 m free-running model (scale 1:45.7), particulars only">
    <source>L, B, d, volume, C_B, x_G, D_P, H_R, A_R: Yasukawa &amp; Yoshimura 2015 (as coefficients/kvlcc2.xml); propeller P/D = 0.721 (at 0.7 R), A_E/A_0 = 0.431, 4 blades: the KVLCC2 propeller of the SIMMAN benchmark (as Yasukawa &amp; Yoshimura's open-water curve, tests/estimation/mmg_estimates_test.cc); U0 = 1.179 m/s (Fn 0.142), rudder rate 15.68 deg/s without servo lag, 35 deg limit: SIMMAN 2008 free-running tests (MARIN); k_zz = 0.25 L as in the MMG implementations</source>
    <particulars>
      <particular name="L" value="7.00" unit="m"/>
      <particular name="B" value="1.27" unit="m"/>
      <particular name="T" value="0.46" unit="m"/>
      <particular name="displacement" value="3.27" unit="m^3"/>
      <particular name="CB" value="0.810" unit="-"/>
      <particular name="xG" value="0.25" unit="m"/>
      <particular name="k_zz" value="1.75" unit="m"/>
      <particular name="U0" value="1.179" unit="m/s"/>
      <particular name="rho" value="1025" unit="kg/m^3"/>
      <particular name="D_P" value="0.216" unit="m"/>
      <particular name="P_D" value="0.721" unit="-"/>
      <particular name="AE_A0" value="0.431" unit="-"/>
      <particular name="blades" value="4" unit="-"/>
      <particular name="H_R" value="0.345" unit="m"/>
      <particular name="A_R" value="0.0539" unit="m^2"/>
      <particular name="rudder_max_deg" value="35" unit="deg"/>
      <particular name="rudder_rate_max_degps" value="15.68" unit="deg/s"/>
      <particular name="rudder_time_constant" value="0" unit="s"/>
    </particulars>
    <coefficient_set name="estimated" model="mmg"/>
  </ship>
</shipfit_database>
