<?xml version="1.0" encoding="UTF-8"?>
<!-- A harbour study: the Esso Osaka 3 m model of Miyauchi et al. (2022) in the harbour family
     (docs/harbour.md): turning, zigzag and the crash stop with its IMO track-reach check, the sensitivity of
     the stopping distances to the astern thrust and the hull resistance, and their Monte-Carlo spread.
     Run it with shipfit report, giving the option study the value trials/esso-osaka-study.xml and the
     option out the value esso-report.html (docs/report.md). -->
<study version="1" title="Esso Osaka 3 m (harbour MMG): turning, zigzag and crash stop"
       ship="../coefficients/esso-osaka.xml#esso-osaka-3m" set="miyauchi2022-efd">
  <description>Standard manoeuvres and the full-astern stopping test of the Esso Osaka 3 m free-running model
    with the tank-test set of Miyauchi et al. (2022) at 8 rps (self-propelled at U0 = 0.3163 m/s); the stopping
    distances' elasticities to the astern thrust coefficients and the hull's resistance ahead and astern.</description>

  <manoeuvre spec="turn:35"/>
  <manoeuvre spec="zigzag:20/20"/>
  <manoeuvre spec="stop:-8/5"/>

  <sensitivity manoeuvre="stop:-8/5" coefficients="c0,c1,c2,X0F,X0A,Yv,Nr,CD"
               metrics="head_reach_m,track_reach_m,time_to_stop_s"/>
  <uncertainty manoeuvre="stop:-8/5" sigma="0.05" coefficients="c0,c1,X0F,X0A" samples="50" seed="1"/>
</study>
