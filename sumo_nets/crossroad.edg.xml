<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="N2C" from="N" to="C" type="arm"/>
    <edge id="C2N" from="C" to="N" type="arm"/>
    <edge id="S2C" from="S" to="C" type="arm"/>
    <edge id="C2S" from="C" to="S" type="arm"/>
    <edge id="E2C" from="E" to="C" type="arm"/>
    <edge id="C2E" from="C" to="E" type="arm"/>
    <edge id="W2C" from="W" to="C" type="arm"/>
    <edge id="C2W" from="C" to="W" type="arm"/>
</edges>
