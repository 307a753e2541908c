<?xml version="1.0" encoding="UTF-8"?>
<!-- KVLCC2 (SIMMAN benchmark tanker), MMG standard-method parameters of Yasukawa & Yoshimura (2015).
     Built from the parameter tables of Yasukawa & Yoshimura (2015); docs/mmg.md compares shipfit with
     the SIMMAN free-running tests. The revolutions are an input: run with the rpm option set to
     self-propelled (about 11.85 rps for the 7 m model at U0 = 1.179 m/s) or to a number N of rps. -->
<shipfit_database version="1">
  <ship id="kvlcc2-7m" name="KVLCC2 7 m free-running model (scale 1:45.7)">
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
    </particulars>
    <coefficient_set name="yasukawa2015" model="mmg">
      <citation>Yasukawa &amp; Yoshimura 2015, J. Mar. Sci. Technol. 20:37-52, doi 10.1007/s00773-014-0293-y</citation>
      <coefficient name="R0" value="0.022" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="Xvv" value="-0.040" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="Xvr" value="0.002" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="Xrr" value="0.011" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="Xvvvv" value="0.771" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="Yv" value="-0.315" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="Yr" value="0.083" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="Yvvv" value="-1.607" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="Yvvr" value="0.379" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="Yvrr" value="-0.391" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="Yrrr" value="0.008" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="Nv" value="-0.137" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="Nr" value="-0.049" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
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
    </coefficient_set>
  </ship>
  <ship id="kvlcc2-320m" name="KVLCC2 full scale">
    <source>L = 320 m, B = 58 m, d = 20.8 m, volume 312600 m^3, x_G = 11.2 m, D_P = 9.86 m, A_R = 112.5 m^2, D_P/H_R = 0.626: Yasukawa &amp; Yoshimura 2015; U0 = 15.5 kn, rudder rate 2.32 deg/s: SIMMAN 2020 case 1.2; the non-dimensional set of the 7 m model</source>
    <particulars>
      <particular name="L" value="320.0" unit="m"/>
      <particular name="B" value="58.0" unit="m"/>
      <particular name="T" value="20.8" unit="m"/>
      <particular name="displacement" value="312600" unit="m^3"/>
      <particular name="CB" value="0.810" unit="-"/>
      <particular name="xG" value="11.2" unit="m"/>
      <particular name="k_zz" value="80.0" unit="m"/>
      <particular name="U0" value="7.97" unit="m/s"/>
      <particular name="rho" value="1025" unit="kg/m^3"/>
      <particular name="D_P" value="9.86" unit="m"/>
      <particular name="H_R" value="15.75" unit="m"/>
      <particular name="A_R" value="112.5" unit="m^2"/>
      <particular name="rudder_max_deg" value="35" unit="deg"/>
      <particular name="rudder_rate_max_degps" value="2.32" unit="deg/s"/>
      <particular name="rudder_time_constant" value="0" unit="s"/>
    </particulars>
    <coefficient_set name="yasukawa2015" model="mmg">
      <citation>Yasukawa &amp; Yoshimura 2015, J. Mar. Sci. Technol. 20:37-52, doi 10.1007/s00773-014-0293-y</citation>
      <coefficient name="R0" value="0.022" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="Xvv" value="-0.040" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="Xvr" value="0.002" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="Xrr" value="0.011" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="Xvvvv" value="0.771" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="Yv" value="-0.315" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="Yr" value="0.083" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="Yvvv" value="-1.607" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="Yvvr" value="0.379" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="Yvrr" value="-0.391" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="Yrrr" value="0.008" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="Nv" value="-0.137" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
      <coefficient name="Nr" value="-0.049" provenance="published" source="Yasukawa &amp; Yoshimura 2015"/>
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
    </coefficient_set>
  </ship>
</shipfit_database>
