<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="RE2RN" from="RE" to="RN" type="ring" shape="20.00,0.00 19.32,5.18 17.32,10.00 14.14,14.14 10.00,17.32 5.18,19.32 0.00,20.00"/>
    <edge id="RN2RW" from="RN" to="RW" type="ring" shape="0.00,20.00 -5.18,19.32 -10.00,17.32 -14.14,14.14 -17.32,10.00 -19.32,5.18 -20.00,0.00"/>
    <edge id="RW2RS" from="RW" to="RS" type="ring" shape="-20.00,0.00 -19.32,-5.18 -17.32,-10.00 -14.14,-14.14 -10.00,-17.32 -5.18,-19.32 -0.00,-20.00"/>
    <edge id="RS2RE" from="RS" to="RE" type="ring" shape="-0.00,-20.00 5.18,-19.32 10.00,-17.32 14.14,-14.14 17.32,-10.00 19.32,-5.18 20.00,-0.00"/>
    <edge id="N2RN" from="N" to="RN" type="arm"/>
    <edge id="RN2N" from="RN" to="N" type="arm"/>
    <edge id="W2RW" from="W" to="RW" type="arm"/>
    <edge id="RW2W" from="RW" to="W" type="arm"/>
    <edge id="S2RS" from="S" to="RS" type="arm"/>
    <edge id="RS2S" from="RS" to="S" type="arm"/>
    <edge id="E2RE" from="E" to="RE" type="arm"/>
    <edge id="RE2E" from="RE" to="E" type="arm"/>
    <roundabout nodes="RN RW RS RE" edges="RE2RN RN2RW RW2RS RS2RE"/>
</edges>
