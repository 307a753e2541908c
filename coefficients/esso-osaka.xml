<?xml version="1.0" encoding="UTF-8"?>
<!-- Esso Osaka 3 m model (scale about 1:108), the harbour MMG family (model="mmg-harbour",
     docs/harbour.md): the tank-test (EFD) parameter set identified for automatic berthing by
     Miyauchi, Maki, Umeda, Rachman and Akimoto (2022), J. Mar. Sci. Technol. 27(2):1065-1083,
     doi 10.1007/s00773-022-00889-3, as shipped with the Osaka University simulator
     mmg-1p1r-simulator (NAOE-5thLab). Those data are licensed CC BY-NC 4.0 (attribution,
     non-commercial): the values are facts of a publication, cited here with their source; no code
     of the simulator is used. The Fujiwara wind coefficients are the regression of Fujiwara, Ueno and
     Nimura (1998) evaluated on the windage particulars below (provenance estimated). The revolutions
     are an input of any sign: run with the rpm option (negative = astern) or an n_rps column. -->
<shipfit_database version="1">
  <ship id="esso-osaka-3m" name="Esso Osaka 3 m free-running model (VLCC, scale about 1:108)">
    <source>Particulars: mmg-1p1r-simulator principal_particulars.csv (Miyauchi et al. 2022; CC BY-NC 4.0 data). displacement = m / rho from m' = 0.27078 (m = 244.6 kg at rho = 998); xG = 0.03119 L. U0 = 0.3163 m/s: the steady straight-ahead speed of this model at n = 8 rps (computed with this set, wind of its own motion included; docs/harbour.md). Rudder: 35 deg limit; the servo rate (20 deg/s, no lag) is the Froude-scaled IMO rate of the full-scale ship (2.32 deg/s x sqrt(108)) and replays of recorded rudder angles follow the record (docs/harbour.md).</source>
    <particulars>
      <particular name="L" value="3.0" unit="m"/>
      <particular name="B" value="0.48925" unit="m"/>
      <particular name="T" value="0.20114" unit="m"/>
      <particular name="displacement" value="0.2450911014" unit="m^3"/>
      <particular name="xG" value="0.09357" unit="m"/>
      <particular name="U0" value="0.3163" unit="m/s"/>
      <particular name="rho" value="998" unit="kg/m^3"/>
      <particular name="D_P" value="0.084" unit="m"/>
      <particular name="P_D" value="0.7151" unit="-"/>
      <particular name="A_R" value="0.01063" unit="m^2"/>
      <particular name="rudder_aspect_ratio" value="1.539" unit="-"/>
      <particular name="x_rudder" value="-1.5" unit="m"/>
      <particular name="rudder_max_deg" value="35" unit="deg"/>
      <particular name="rudder_rate_max_degps" value="20" unit="deg/s"/>
      <particular name="rudder_time_constant" value="0" unit="s"/>
      <particular name="rho_air" value="1.225" unit="kg/m^3"/>
      <particular name="A_T" value="0.13544" unit="m^2"/>
      <particular name="A_L" value="0.52038" unit="m^2"/>
      <particular name="A_OD" value="0.1423" unit="m^2"/>
      <particular name="LCW" value="-0.01299" unit="m"/>
      <particular name="LCBR" value="-0.06209" unit="m"/>
      <particular name="HBR" value="0.294" unit="m"/>
      <particular name="HC" value="0.10359" unit="m"/>
    </particulars>
    <coefficient_set name="miyauchi2022-efd" model="mmg-harbour">
      <citation>Miyauchi, Y., Maki, A., Umeda, N., Rachman, D. M., Akimoto, Y. (2022). System parameter exploration of ship maneuvering model for automatic docking/berthing using CMA-ES. J. Mar. Sci. Technol. 27(2), 1065-1083, doi 10.1007/s00773-022-00889-3; hull model of Yoshimura, Nakao and Ishibashi (2009), MARSIM 2009; wind of Fujiwara, Ueno and Nimura (1998), J. Soc. Naval Archit. Japan 183</citation>
      <coefficient name="mx" value="0.0467" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name massx_nd)"/>
      <coefficient name="my" value="0.2579" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name massy_nd)"/>
      <coefficient name="IzJz" value="0.0286" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name IzzJzz_nd)"/>
      <coefficient name="X0F" value="-0.02139" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name xuu_nd)"/>
      <coefficient name="X0A" value="-0.03189" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name coeff_drag_aft)"/>
      <coefficient name="Xvr" value="-0.0081" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name xvr_nd)"/>
      <coefficient name="Yv" value="-0.3728" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name yv_nd)"/>
      <coefficient name="Yr" value="0.116" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name yr_nd)"/>
      <coefficient name="Nv" value="-0.1458" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name nv_nd)"/>
      <coefficient name="Nr" value="-0.04849" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name nr_nd)"/>
      <coefficient name="CD" value="0.9665" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name coeff_drag_sway)"/>
      <coefficient name="CrY" value="2.217" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name cry_cross_flow)"/>
      <coefficient name="CrN" value="0.8097" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name crn_cross_flow)"/>
      <coefficient name="k0" value="0.3278" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name kt_coeff0)"/>
      <coefficient name="k1" value="-0.3323" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name kt_coeff1)"/>
      <coefficient name="k2" value="-0.156" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name kt_coeff2)"/>
      <coefficient name="tP" value="0.22" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name t_prop)"/>
      <coefficient name="wP0" value="0.614" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name w_prop_zero)"/>
      <coefficient name="tauP" value="0.871" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name tau_prop)"/>
      <coefficient name="CP" value="-0.359" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name coeff_cp_prop)"/>
      <coefficient name="xP" value="-0.517" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name xp_prop_nd)"/>
      <coefficient name="a0" value="-7.9e-05" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name ai_coeff_prop0)"/>
      <coefficient name="a1" value="0.00799" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name ai_coeff_prop1)"/>
      <coefficient name="a2" value="-0.00493" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name ai_coeff_prop2)"/>
      <coefficient name="a3" value="-0.00587" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name ai_coeff_prop3)"/>
      <coefficient name="a4" value="-0.000558" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name ai_coeff_prop4)"/>
      <coefficient name="a5" value="0.00508" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name ai_coeff_prop5)"/>
      <coefficient name="a6" value="0.0017" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name ai_coeff_prop6)"/>
      <coefficient name="a7" value="0.000916" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name ai_coeff_prop7)"/>
      <coefficient name="b0" value="3.5e-05" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name bi_coeff_prop0)"/>
      <coefficient name="b1" value="-0.00317" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name bi_coeff_prop1)"/>
      <coefficient name="b2" value="0.00196" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name bi_coeff_prop2)"/>
      <coefficient name="b3" value="0.00233" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name bi_coeff_prop3)"/>
      <coefficient name="b4" value="0.000225" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name bi_coeff_prop4)"/>
      <coefficient name="b5" value="-0.00216" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name bi_coeff_prop5)"/>
      <coefficient name="b6" value="6.27e-05" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name bi_coeff_prop6)"/>
      <coefficient name="b7" value="6.25e-05" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name bi_coeff_prop7)"/>
      <coefficient name="c0" value="-0.251" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name ci_coeff_prop0)"/>
      <coefficient name="c1" value="-0.175" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name ci_coeff_prop1)"/>
      <coefficient name="c2" value="0.33" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name ci_coeff_prop2)"/>
      <coefficient name="c3" value="-0.233" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name ci_coeff_prop3)"/>
      <coefficient name="tR" value="0.19" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name t_rudder)"/>
      <coefficient name="aH" value="0.393" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name ah_rudder)"/>
      <coefficient name="xH" value="-0.45" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name xh_rudder_nd)"/>
      <coefficient name="lR" value="-1.08" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name lr_rudder_nd)"/>
      <coefficient name="kx" value="0.288" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name kx_rudder)"/>
      <coefficient name="kx_rev" value="0.144" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name kx_rudder_reverse)"/>
      <coefficient name="epsilon" value="1.42" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name epsilon_rudder)"/>
      <coefficient name="cpr" value="-0.176" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name cpr_rudder)"/>
      <coefficient name="gammaN" value="0.4406" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name gammaN_rudder)"/>
      <coefficient name="gammaP" value="0.3506" provenance="published" source="Miyauchi et al. 2022, EFD set (lab name gammaP_rudder)"/>
      <coefficient name="wind_X0" value="-0.010466204998894673" provenance="estimated" source="Fujiwara et al. 1998 regression on the windage particulars of this ship"/>
      <coefficient name="wind_X1" value="-0.8219919564319993" provenance="estimated" source="Fujiwara et al. 1998 regression on the windage particulars of this ship"/>
      <coefficient name="wind_X3" value="0.060273613257497895" provenance="estimated" source="Fujiwara et al. 1998 regression on the windage particulars of this ship"/>
      <coefficient name="wind_X5" value="0.0445582213610391" provenance="estimated" source="Fujiwara et al. 1998 regression on the windage particulars of this ship"/>
      <coefficient name="wind_Y1" value="1.0581720825172258" provenance="estimated" source="Fujiwara et al. 1998 regression on the windage particulars of this ship"/>
      <coefficient name="wind_Y3" value="0.0023214632949092665" provenance="estimated" source="Fujiwara et al. 1998 regression on the windage particulars of this ship"/>
      <coefficient name="wind_Y5" value="-0.015293451706738998" provenance="estimated" source="Fujiwara et al. 1998 regression on the windage particulars of this ship"/>
      <coefficient name="wind_N1" value="-0.03072779808740956" provenance="estimated" source="Fujiwara et al. 1998 regression on the windage particulars of this ship"/>
      <coefficient name="wind_N2" value="0.10411637035092246" provenance="estimated" source="Fujiwara et al. 1998 regression on the windage particulars of this ship"/>
      <coefficient name="wind_N3" value="-0.0008803014758436215" provenance="estimated" source="Fujiwara et al. 1998 regression on the windage particulars of this ship"/>
    </coefficient_set>
  </ship>
</shipfit_database>
