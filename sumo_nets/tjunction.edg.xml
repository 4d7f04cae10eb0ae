<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="W2C" from="W" to="C" type="main"/>
    <edge id="C2W" from="C" to="W" type="main"/>
    <edge id="E2C" from="E" to="C" type="main"/>
    <edge id="C2E" from="C" to="E" type="main"/>
    <edge id="S2C" from="S" to="C" type="side"/>
    <edge id="C2S" from="C" to="S" type="side"/>
</edges>
