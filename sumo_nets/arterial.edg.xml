<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="W2J0" from="W" to="J0" type="main"/>
    <edge id="J02W" from="J0" to="W" type="main"/>
    <edge id="J02J1" from="J0" to="J1" type="main"/>
    <edge id="J12J0" from="J1" to="J0" type="main"/>
    <edge id="J12J2" from="J1" to="J2" type="main"/>
    <edge id="J22J1" from="J2" to="J1" type="main"/>
    <edge id="J22E" from="J2" to="E" type="main"/>
    <edge id="E2J2" from="E" to="J2" type="main"/>
    <edge id="J0N2J0" from="J0N" to="J0" type="side"/>
    <edge id="J02J0N" from="J0" to="J0N" type="side"/>
    <edge id="J0S2J0" from="J0S" to="J0" type="side"/>
    <edge id="J02J0S" from="J0" to="J0S" type="side"/>
    <edge id="J1N2J1" from="J1N" to="J1" type="side"/>
    <edge id="J12J1N" from="J1" to="J1N" type="side"/>
    <edge id="J1S2J1" from="J1S" to="J1" type="side"/>
    <edge id="J12J1S" from="J1" to="J1S" type="side"/>
    <edge id="J2N2J2" from="J2N" to="J2" type="side"/>
    <edge id="J22J2N" from="J2" to="J2N" type="side"/>
    <edge id="J2S2J2" from="J2S" to="J2" type="side"/>
    <edge id="J22J2S" from="J2" to="J2S" type="side"/>
</edges>
