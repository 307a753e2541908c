<?xml version="1.0" encoding="UTF-8"?>
<!-- The start of the sea-trial tutorial (README): the KVLCC2 7 m model with its windage areas and,
     as a user with a sister ship's captive tests would have them, linear hull derivatives 10-15 %
     off the truth behind trials/kvlcc2-sea (truth.xml). The wind coefficients are filled with
     shipfit fill (Isherwood 1972) in the tutorial. -->
<shipfit_database version="1">
  <ship id="kvlcc2-7m-start" name="Start of the sea-trial tutorial: KVLCC2 7 m with a sister ship's linear hull derivatives">
    <source>L, B, d, volume, x_G, D_P, H_R, A_R: Yasukawa &amp; Yoshimura 2015; U0 = 1.179 m/s (Fn 0.142), rudder rate 15.68 deg/s without servo lag, 35 deg limit: SIMMAN 2008 free-running tests (MARIN); k_zz = 0.25 L as in the MMG implementations</source>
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
      <particular name="H_R" value="0.345" unit="m"/>
      <particular name="A_R" value="0.0539" unit="m^2"/>
      <particular name="rudder_max_deg" value="35" unit="deg"/>
      <particular name="rudder_rate_max_degps" value="15.68" unit="deg/s"/>
      <particular name="rudder_time_constant" value="0" unit="s"/>
      <particular name="A_T" value="0.75" unit="m^2"/>
      <particular name="A_L" value="2.30" unit="m^2"/>
    </particulars>
    <coefficient_set name="yasukawa2015" model="mmg">
      <citation>Yasukawa &amp; Yoshimura 2015, J. Mar. Sci. Technol. 20:37-52, doi 10.1007/s00773-014-0293-y</citation>
      <coefficient name="R0" value="0.022" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="Xvv" value="-0.040" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="Xvr" value="0.002" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="Xrr" value="0.011" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="Xvvvv" value="0.771" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="Yv" value="-0.3622" provenance="estimated" source="sister ship: Yasukawa &amp; Yoshimura 2015 x 1.15 (tutorial start)"/>
      <coefficient name="Yr" value="0.0747" provenance="estimated" source="sister ship: Yasukawa &amp; Yoshimura 2015 x 0.90 (tutorial start)"/>
      <coefficient name="Yvvv" value="-1.607" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="Yvvr" value="0.379" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="Yvrr" value="-0.391" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="Yrrr" value="0.008" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="Nv" value="-0.1507" provenance="estimated" source="sister ship: Yasukawa &amp; Yoshimura 2015 x 1.10 (tutorial start)"/>
      <coefficient name="Nr" value="-0.04165" provenance="estimated" source="sister ship: Yasukawa &amp; Yoshimura 2015 x 0.85 (tutorial start)"/>
      <coefficient name="Nvvv" value="-0.030" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="Nvvr" value="-0.294" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="Nvrr" value="0.055" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="Nrrr" value="-0.013" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="mx" value="0.022" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="my" value="0.223" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="Jz" value="0.011" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="tP" value="0.220" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="wP0" value="0.40" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="k0" value="0.2931" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="k1" value="-0.2753" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="k2" value="-0.1385" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="xP" value="-0.48" provenance="published" source="Yasukawa &amp; Yoshimura 2015 (x_P' = -0.48 as in the paper; one public script uses -0.69)"/>
      <coefficient name="C1" value="2.0" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="C2pos" value="1.6" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="C2neg" value="1.1" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="tR" value="0.387" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="aH" value="0.312" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="xH" value="-0.464" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="xR" value="-0.500" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="lR" value="-0.710" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="gammaRneg" value="0.395" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="gammaRpos" value="0.640" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="epsilon" value="1.09" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="kappa" value="0.50" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="falpha" value="2.747" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="wind_cx" value="0.878532" provenance="estimated" source="least-squares fit over 0..180 deg of Isherwood (1972), Trans. RINA 115 [isherwood1972:cx] C_X = -c_X cos(gamma_A); defaults: L_oa = L, A_SS = 0.2 A_L, S = L_oa + 2 A_L/L_oa, C = 0.5 L_oa, M = 1"/>
      <coefficient name="wind_cy" value="0.744355" provenance="estimated" source="least-squares fit over 0..180 deg of Isherwood (1972), Trans. RINA 115 [isherwood1972:cy] C_Y = -c_Y sin(gamma_A); defaults: L_oa = L, A_SS = 0.2 A_L, S = L_oa + 2 A_L/L_oa, C = 0.5 L_oa, M = 1"/>
      <coefficient name="wind_cn" value="0.0669967" provenance="estimated" source="least-squares fit over 0..180 deg of Isherwood (1972), Trans. RINA 115 [isherwood1972:cn] C_N = -c_N sin(2 gamma_A), moment arm converted from L_oa to L; defaults: L_oa = L, A_SS = 0.2 A_L, S = L_oa + 2 A_L/L_oa, C = 0.5 L_oa, M = 1"/>
    </coefficient_set>
  </ship>
</shipfit_database>
