<?xml version="1.0" encoding="UTF-8"?>
<!-- An MMG study: the KVLCC2 7 m model of Yasukawa & Yoshimura (2015), self-propelled (the report
     runs propelled models at their self-propulsion revolutions), with the sensitivity of the
     turning circle to hull and rudder parameters and its Monte-Carlo uncertainty.
     Run it with shipfit report, giving the option study the value trials/kvlcc2-study.xml and the
     option out the value kvlcc2-report.html (docs/report.md). -->
<study version="1" title="KVLCC2 (MMG standard method): turning and zigzag, sensitivity and uncertainty"
       ship="../coefficients/kvlcc2.xml#kvlcc2-7m" set="yasukawa2015">
  <description>Standard manoeuvres of the KVLCC2 7 m free-running model predicted with the MMG set of
    Yasukawa and Yoshimura (2015) at the self-propulsion revolutions (docs/mmg.md compares them with the SIMMAN
    free-running tests), the elasticities of the turning circle to the hull derivatives and rudder parameters, and
    the spread of its characteristics for 5 % uncertainty on the linear hull derivatives.</description>

  <manoeuvre spec="turn:35"/>
  <manoeuvre spec="turn:-35"/>
  <manoeuvre spec="zigzag:10/10"/>
  <manoeuvre spec="zigzag:20/20"/>

  <sensitivity manoeuvre="turn:35" coefficients="Yv,Yr,Nv,Nr,tP,wP0,aH,epsilon,gammaRpos,falpha"
               metrics="advance_m,tactical_diameter_m,t90_s"/>
  <uncertainty manoeuvre="turn:35" sigma="0.05" coefficients="Yv,Yr,Nv,Nr" samples="100" seed="1"/>
</study>
