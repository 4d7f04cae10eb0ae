<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12T05:00:40.994992+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="roundabout.nod.xml"/>
        <edge-files value="roundabout.edg.xml"/>
        <type-files value="roundabout.typ.xml"/>
    </input>

    <output>
        <output-file value="roundabout.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.corner-detail value="5"/>
    </junctions>

    <pedestrian>
        <crossings.guess value="true"/>
        <walkingareas value="true"/>
    </pedestrian>

    <report>
        <no-warnings value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-120.00,-120.00,120.00,120.00" origBoundary="-120.00,-120.00,120.00,120.00" projParameter="!"/>

    <type id="arm" priority="1" numLanes="1" speed="11.11" width="3.30" sidewalkWidth="2.00" bikeLaneWidth="1.50"/>
    <type id="ring" priority="2" numLanes="1" speed="8.33" width="4.50" sidewalkWidth="2.00"/>

    <edge id=":E_w0" function="walkingarea">
        <lane id=":E_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="120.00,4.80 120.00,6.80 120.00,-6.80 120.00,-4.80"/>
    </edge>
    <edge id=":N_w0" function="walkingarea">
        <lane id=":N_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="-4.80,120.00 -6.80,120.00 6.80,120.00 4.80,120.00"/>
    </edge>
    <edge id=":RE_0" function="internal">
        <lane id=":RE_0_0" index="0" allow="bicycle" speed="6.60" length="6.91" width="1.50" shape="27.16,4.05 25.61,4.31 24.25,5.08 23.09,6.37 22.14,8.17"/>
        <lane id=":RE_0_1" index="1" disallow="pedestrian bicycle" speed="7.76" length="9.26" width="4.50" shape="27.16,1.65 25.28,2.02 23.59,3.14 22.08,5.00 20.75,7.60"/>
    </edge>
    <edge id=":RE_2" function="internal">
        <lane id=":RE_2_0" index="0" allow="bicycle" speed="6.91" length="2.15" width="1.50" shape="22.14,-8.17 23.09,-6.37 23.16,-6.29"/>
        <lane id=":RE_2_1" index="1" disallow="pedestrian bicycle" speed="7.86" length="4.64" width="3.30" shape="20.75,-7.60 22.08,-5.00 23.16,-3.66"/>
    </edge>
    <edge id=":RE_4" function="internal">
        <lane id=":RE_4_0" index="0" disallow="pedestrian" speed="8.33" length="15.60" width="4.50" shape="20.75,-7.60 21.93,-3.80 22.33,0.00 21.93,3.80 20.75,7.60"/>
    </edge>
    <edge id=":RE_5" function="internal">
        <lane id=":RE_5_0" index="0" allow="bicycle" speed="6.91" length="4.77" width="1.50" shape="23.16,-6.29 24.25,-5.08 25.61,-4.31 27.16,-4.05"/>
        <lane id=":RE_5_1" index="1" disallow="pedestrian bicycle" speed="7.86" length="4.62" width="3.30" shape="23.16,-3.66 23.59,-3.14 25.28,-2.02 27.16,-1.65"/>
    </edge>
    <edge id=":RE_c0" function="crossing" crossingEdges="RE2E E2RE">
        <lane id=":RE_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="25.16,-4.80 25.16,4.80" outlineShape="27.16,-4.90 27.16,4.90 23.16,7.67 25.01,8.43 27.16,6.80 27.16,4.80 23.16,7.66 23.16,-7.66 23.37,-7.34 23.99,-6.43 24.67,-5.72 25.43,-5.21 26.26,-4.90"/>
    </edge>
    <edge id=":RE_w0" function="walkingarea">
        <lane id=":RE_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.16" width="4.00" shape="23.16,7.67 25.01,8.43 27.16,6.80 27.16,4.80 26.26,4.90 25.43,5.21 24.67,5.72 23.99,6.43 23.37,7.34"/>
    </edge>
    <edge id=":RE_w1" function="walkingarea">
        <lane id=":RE_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.16" width="4.00" shape="27.16,-4.80 27.16,-6.80 25.01,-8.43 23.16,-7.67 23.37,-7.34 23.99,-6.43 24.67,-5.72 25.43,-5.21 26.26,-4.90"/>
    </edge>
    <edge id=":RN_0" function="internal">
        <lane id=":RN_0_0" index="0" allow="bicycle" speed="6.60" length="6.91" width="1.50" shape="-4.05,27.16 -4.31,25.61 -5.08,24.25 -6.37,23.09 -8.17,22.14"/>
        <lane id=":RN_0_1" index="1" disallow="pedestrian bicycle" speed="7.76" length="9.26" width="4.50" shape="-1.65,27.16 -2.02,25.28 -3.14,23.59 -5.00,22.08 -7.60,20.75"/>
    </edge>
    <edge id=":RN_2" function="internal">
        <lane id=":RN_2_0" index="0" allow="bicycle" speed="6.91" length="2.15" width="1.50" shape="8.17,22.14 6.37,23.09 6.29,23.16"/>
        <lane id=":RN_2_1" index="1" disallow="pedestrian bicycle" speed="7.86" length="4.64" width="3.30" shape="7.60,20.75 5.00,22.08 3.66,23.16"/>
    </edge>
    <edge id=":RN_4" function="internal">
        <lane id=":RN_4_0" index="0" disallow="pedestrian" speed="8.33" length="15.60" width="4.50" shape="7.60,20.75 3.80,21.93 -0.00,22.33 -3.80,21.93 -7.60,20.75"/>
    </edge>
    <edge id=":RN_5" function="internal">
        <lane id=":RN_5_0" index="0" allow="bicycle" speed="6.91" length="4.77" width="1.50" shape="6.29,23.16 5.08,24.25 4.31,25.61 4.05,27.16"/>
        <lane id=":RN_5_1" index="1" disallow="pedestrian bicycle" speed="7.86" length="4.62" width="3.30" shape="3.66,23.16 3.14,23.59 2.02,25.28 1.65,27.16"/>
    </edge>
    <edge id=":RN_c0" function="crossing" crossingEdges="RN2N N2RN">
        <lane id=":RN_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="4.80,25.16 -4.80,25.16" outlineShape="4.90,27.16 -4.90,27.16 -7.67,23.16 -8.43,25.01 -6.80,27.16 -4.80,27.16 -7.66,23.16 7.66,23.16 7.34,23.37 6.43,23.99 5.72,24.67 5.21,25.43 4.90,26.26"/>
    </edge>
    <edge id=":RN_w0" function="walkingarea">
        <lane id=":RN_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.16" width="4.00" shape="-7.67,23.16 -8.43,25.01 -6.80,27.16 -4.80,27.16 -4.90,26.26 -5.21,25.43 -5.72,24.67 -6.43,23.99 -7.34,23.37"/>
    </edge>
    <edge id=":RN_w1" function="walkingarea">
        <lane id=":RN_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.16" width="4.00" shape="4.80,27.16 6.80,27.16 8.43,25.01 7.67,23.16 7.34,23.37 6.43,23.99 5.72,24.67 5.21,25.43 4.90,26.26"/>
    </edge>
    <edge id=":RS_0" function="internal">
        <lane id=":RS_0_0" index="0" allow="bicycle" speed="6.60" length="6.91" width="1.50" shape="4.05,-27.16 4.31,-25.61 5.08,-24.25 6.37,-23.09 8.17,-22.14"/>
        <lane id=":RS_0_1" index="1" disallow="pedestrian bicycle" speed="7.76" length="9.26" width="4.50" shape="1.65,-27.16 2.02,-25.28 3.14,-23.59 5.00,-22.08 7.60,-20.75"/>
    </edge>
    <edge id=":RS_2" function="internal">
        <lane id=":RS_2_0" index="0" allow="bicycle" speed="6.91" length="2.15" width="1.50" shape="-8.17,-22.14 -6.37,-23.09 -6.29,-23.16"/>
        <lane id=":RS_2_1" index="1" disallow="pedestrian bicycle" speed="7.86" length="4.64" width="3.30" shape="-7.60,-20.75 -5.00,-22.08 -3.66,-23.16"/>
    </edge>
    <edge id=":RS_4" function="internal">
        <lane id=":RS_4_0" index="0" disallow="pedestrian" speed="8.33" length="15.60" width="4.50" shape="-7.60,-20.75 -3.80,-21.93 0.00,-22.33 3.80,-21.93 7.60,-20.75"/>
    </edge>
    <edge id=":RS_5" function="internal">
        <lane id=":RS_5_0" index="0" allow="bicycle" speed="6.91" length="4.77" width="1.50" shape="-6.29,-23.16 -5.08,-24.25 -4.31,-25.61 -4.05,-27.16"/>
        <lane id=":RS_5_1" index="1" disallow="pedestrian bicycle" speed="7.86" length="4.62" width="3.30" shape="-3.66,-23.16 -3.14,-23.59 -2.02,-25.28 -1.65,-27.16"/>
    </edge>
    <edge id=":RS_c0" function="crossing" crossingEdges="RS2S S2RS">
        <lane id=":RS_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="-4.80,-25.16 4.80,-25.16" outlineShape="-4.90,-27.16 4.90,-27.16 7.67,-23.16 8.43,-25.01 6.80,-27.16 4.80,-27.16 7.66,-23.16 -7.66,-23.16 -7.34,-23.37 -6.43,-23.99 -5.72,-24.67 -5.21,-25.43 -4.90,-26.26"/>
    </edge>
    <edge id=":RS_w0" function="walkingarea">
        <lane id=":RS_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.16" width="4.00" shape="7.67,-23.16 8.43,-25.01 6.80,-27.16 4.80,-27.16 4.90,-26.26 5.21,-25.43 5.72,-24.67 6.43,-23.99 7.34,-23.37"/>
    </edge>
    <edge id=":RS_w1" function="walkingarea">
        <lane id=":RS_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.16" width="4.00" shape="-4.80,-27.16 -6.80,-27.16 -8.43,-25.01 -7.67,-23.16 -7.34,-23.37 -6.43,-23.99 -5.72,-24.67 -5.21,-25.43 -4.90,-26.26"/>
    </edge>
    <edge id=":RW_0" function="internal">
        <lane id=":RW_0_0" index="0" allow="bicycle" speed="6.91" length="2.15" width="1.50" shape="-22.14,8.17 -23.09,6.37 -23.16,6.29"/>
        <lane id=":RW_0_1" index="1" disallow="pedestrian bicycle" speed="7.86" length="4.64" width="3.30" shape="-20.75,7.60 -22.08,5.00 -23.16,3.66"/>
    </edge>
    <edge id=":RW_2" function="internal">
        <lane id=":RW_2_0" index="0" disallow="pedestrian" speed="8.33" length="15.60" width="4.50" shape="-20.75,7.60 -21.93,3.80 -22.33,-0.00 -21.93,-3.80 -20.75,-7.60"/>
    </edge>
    <edge id=":RW_5" function="internal">
        <lane id=":RW_5_0" index="0" allow="bicycle" speed="6.91" length="4.77" width="1.50" shape="-23.16,6.29 -24.25,5.08 -25.61,4.31 -27.16,4.05"/>
        <lane id=":RW_5_1" index="1" disallow="pedestrian bicycle" speed="7.86" length="4.62" width="3.30" shape="-23.16,3.66 -23.59,3.14 -25.28,2.02 -27.16,1.65"/>
    </edge>
    <edge id=":RW_3" function="internal">
        <lane id=":RW_3_0" index="0" allow="bicycle" speed="6.60" length="6.91" width="1.50" shape="-27.16,-4.05 -25.61,-4.31 -24.25,-5.08 -23.09,-6.37 -22.14,-8.17"/>
        <lane id=":RW_3_1" index="1" disallow="pedestrian bicycle" speed="7.76" length="9.26" width="4.50" shape="-27.16,-1.65 -25.28,-2.02 -23.59,-3.14 -22.08,-5.00 -20.75,-7.60"/>
    </edge>
    <edge id=":RW_c0" function="crossing" crossingEdges="RW2W W2RW">
        <lane id=":RW_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="-25.16,4.80 -25.16,-4.80" outlineShape="-27.16,4.90 -27.16,-4.90 -23.16,-7.67 -25.01,-8.43 -27.16,-6.80 -27.16,-4.80 -23.16,-7.66 -23.16,7.66 -23.37,7.34 -23.99,6.43 -24.67,5.72 -25.43,5.21 -26.26,4.90"/>
    </edge>
    <edge id=":RW_w0" function="walkingarea">
        <lane id=":RW_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.16" width="4.00" shape="-27.16,4.80 -27.16,6.80 -25.01,8.43 -23.16,7.67 -23.37,7.34 -23.99,6.43 -24.67,5.72 -25.43,5.21 -26.26,4.90"/>
    </edge>
    <edge id=":RW_w1" function="walkingarea">
        <lane id=":RW_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.16" width="4.00" shape="-23.16,-7.67 -25.01,-8.43 -27.16,-6.80 -27.16,-4.80 -26.26,-4.90 -25.43,-5.21 -24.67,-5.72 -23.99,-6.43 -23.37,-7.34"/>
    </edge>
    <edge id=":S_w0" function="walkingarea">
        <lane id=":S_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="4.80,-120.00 6.80,-120.00 -6.80,-120.00 -4.80,-120.00"/>
    </edge>
    <edge id=":W_w0" function="walkingarea">
        <lane id=":W_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="-120.00,-4.80 -120.00,-6.80 -120.00,6.80 -120.00,4.80"/>
    </edge>

    <edge id="E2RE" from="E" to="RE" priority="1" type="arm">
        <lane id="E2RE_0" index="0" allow="pedestrian" speed="11.11" length="92.84" width="2.00" shape="120.00,5.80 27.16,5.80"/>
        <lane id="E2RE_1" index="1" allow="bicycle" speed="11.11" length="92.84" width="1.50" shape="120.00,4.05 27.16,4.05"/>
        <lane id="E2RE_2" index="2" disallow="pedestrian bicycle" speed="11.11" length="92.84" width="3.30" shape="120.00,1.65 27.16,1.65"/>
    </edge>
    <edge id="N2RN" from="N" to="RN" priority="1" type="arm">
        <lane id="N2RN_0" index="0" allow="pedestrian" speed="11.11" length="92.84" width="2.00" shape="-5.80,120.00 -5.80,27.16"/>
        <lane id="N2RN_1" index="1" allow="bicycle" speed="11.11" length="92.84" width="1.50" shape="-4.05,120.00 -4.05,27.16"/>
        <lane id="N2RN_2" index="2" disallow="pedestrian bicycle" speed="11.11" length="92.84" width="3.30" shape="-1.65,120.00 -1.65,27.16"/>
    </edge>
    <edge id="RE2E" from="RE" to="E" priority="1" type="arm">
        <lane id="RE2E_0" index="0" allow="pedestrian" speed="11.11" length="92.84" width="2.00" shape="27.16,-5.80 120.00,-5.80"/>
        <lane id="RE2E_1" index="1" allow="bicycle" speed="11.11" length="92.84" width="1.50" shape="27.16,-4.05 120.00,-4.05"/>
        <lane id="RE2E_2" index="2" disallow="pedestrian bicycle" speed="11.11" length="92.84" width="3.30" shape="27.16,-1.65 120.00,-1.65"/>
    </edge>
    <edge id="RE2RN" from="RE" to="RN" priority="2" type="ring" shape="20.00,0.00 19.32,5.18 17.32,10.00 14.14,14.14 10.00,17.32 5.18,19.32 0.00,20.00">
        <lane id="RE2RN_0" index="0" allow="pedestrian" speed="8.33" length="21.42" width="2.00" shape="24.08,8.05 22.12,12.78 18.06,18.06 12.78,22.12 8.05,24.08"/>
        <lane id="RE2RN_1" index="1" disallow="pedestrian" speed="8.33" length="21.42" width="4.50" shape="20.75,7.60 19.28,11.14 15.74,15.74 11.14,19.28 7.60,20.75"/>
    </edge>
    <edge id="RN2N" from="RN" to="N" priority="1" type="arm">
        <lane id="RN2N_0" index="0" allow="pedestrian" speed="11.11" length="92.84" width="2.00" shape="5.80,27.16 5.80,120.00"/>
        <lane id="RN2N_1" index="1" allow="bicycle" speed="11.11" length="92.84" width="1.50" shape="4.05,27.16 4.05,120.00"/>
        <lane id="RN2N_2" index="2" disallow="pedestrian bicycle" speed="11.11" length="92.84" width="3.30" shape="1.65,27.16 1.65,120.00"/>
    </edge>
    <edge id="RN2RW" from="RN" to="RW" priority="2" type="ring" shape="0.00,20.00 -5.18,19.32 -10.00,17.32 -14.14,14.14 -17.32,10.00 -19.32,5.18 -20.00,0.00">
        <lane id="RN2RW_0" index="0" allow="pedestrian" speed="8.33" length="21.42" width="2.00" shape="-8.05,24.08 -12.78,22.12 -18.06,18.06 -22.12,12.78 -24.08,8.05"/>
        <lane id="RN2RW_1" index="1" disallow="pedestrian" speed="8.33" length="21.42" width="4.50" shape="-7.60,20.75 -11.14,19.28 -15.74,15.74 -19.28,11.14 -20.75,7.60"/>
    </edge>
    <edge id="RS2RE" from="RS" to="RE" priority="2" type="ring" shape="0.00,-20.00 5.18,-19.32 10.00,-17.32 14.14,-14.14 17.32,-10.00 19.32,-5.18 20.00,0.00">
        <lane id="RS2RE_0" index="0" allow="pedestrian" speed="8.33" length="21.42" width="2.00" shape="8.05,-24.08 12.78,-22.12 18.06,-18.06 22.12,-12.78 24.08,-8.05"/>
        <lane id="RS2RE_1" index="1" disallow="pedestrian" speed="8.33" length="21.42" width="4.50" shape="7.60,-20.75 11.14,-19.28 15.74,-15.74 19.28,-11.14 20.75,-7.60"/>
    </edge>
    <edge id="RS2S" from="RS" to="S" priority="1" type="arm">
        <lane id="RS2S_0" index="0" allow="pedestrian" speed="11.11" length="92.84" width="2.00" shape="-5.80,-27.16 -5.80,-120.00"/>
        <lane id="RS2S_1" index="1" allow="bicycle" speed="11.11" length="92.84" width="1.50" shape="-4.05,-27.16 -4.05,-120.00"/>
        <lane id="RS2S_2" index="2" disallow="pedestrian bicycle" speed="11.11" length="92.84" width="3.30" shape="-1.65,-27.16 -1.65,-120.00"/>
    </edge>
    <edge id="RW2RS" from="RW" to="RS" priority="2" type="ring" shape="-20.00,0.00 -19.32,-5.18 -17.32,-10.00 -14.14,-14.14 -10.00,-17.32 -5.18,-19.32 0.00,-20.00">
        <lane id="RW2RS_0" index="0" allow="pedestrian" speed="8.33" length="21.42" width="2.00" shape="-24.08,-8.05 -22.12,-12.78 -18.06,-18.06 -12.78,-22.12 -8.05,-24.08"/>
        <lane id="RW2RS_1" index="1" disallow="pedestrian" speed="8.33" length="21.42" width="4.50" shape="-20.75,-7.60 -19.28,-11.14 -15.74,-15.74 -11.14,-19.28 -7.60,-20.75"/>
    </edge>
    <edge id="RW2W" from="RW" to="W" priority="1" type="arm">
        <lane id="RW2W_0" index="0" allow="pedestrian" speed="11.11" length="92.84" width="2.00" shape="-27.16,5.80 -120.00,5.80"/>
        <lane id="RW2W_1" index="1" allow="bicycle" speed="11.11" length="92.84" width="1.50" shape="-27.16,4.05 -120.00,4.05"/>
        <lane id="RW2W_2" index="2" disallow="pedestrian bicycle" speed="11.11" length="92.84" width="3.30" shape="-27.16,1.65 -120.00,1.65"/>
    </edge>
    <edge id="S2RS" from="S" to="RS" priority="1" type="arm">
        <lane id="S2RS_0" index="0" allow="pedestrian" speed="11.11" length="92.84" width="2.00" shape="5.80,-120.00 5.80,-27.16"/>
        <lane id="S2RS_1" index="1" allow="bicycle" speed="11.11" length="92.84" width="1.50" shape="4.05,-120.00 4.05,-27.16"/>
        <lane id="S2RS_2" index="2" disallow="pedestrian bicycle" speed="11.11" length="92.84" width="3.30" shape="1.65,-120.00 1.65,-27.16"/>
    </edge>
    <edge id="W2RW" from="W" to="RW" priority="1" type="arm">
        <lane id="W2RW_0" index="0" allow="pedestrian" speed="11.11" length="92.84" width="2.00" shape="-120.00,-5.80 -27.16,-5.80"/>
        <lane id="W2RW_1" index="1" allow="bicycle" speed="11.11" length="92.84" width="1.50" shape="-120.00,-4.05 -27.16,-4.05"/>
        <lane id="W2RW_2" index="2" disallow="pedestrian bicycle" speed="11.11" length="92.84" width="3.30" shape="-120.00,-1.65 -27.16,-1.65"/>
    </edge>

    <junction id="E" type="dead_end" x="120.00" y="0.00" incLanes="RE2E_0 RE2E_1 RE2E_2" intLanes="" shape="120.00,0.00 120.00,-6.80 120.00,0.00"/>
    <junction id="N" type="dead_end" x="0.00" y="120.00" incLanes="RN2N_0 RN2N_1 RN2N_2" intLanes="" shape="0.00,120.00 6.80,120.00 0.00,120.00"/>
    <junction id="RE" type="priority" x="20.00" y="0.00" incLanes="E2RE_0 E2RE_1 E2RE_2 RS2RE_0 RS2RE_1 :RE_w1_0" intLanes=":RE_0_0 :RE_0_1 :RE_5_0 :RE_5_1 :RE_4_0 :RE_c0_0" shape="27.16,6.80 27.16,-6.80 26.28,-6.95 25.91,-7.15 25.59,-7.42 25.33,-7.77 25.11,-8.19 18.45,-7.29 19.29,-4.86 19.79,-2.43 19.96,-0.00 19.79,2.43 19.29,4.86 18.45,7.29 25.11,8.19 25.59,7.42 25.91,7.15 26.28,6.95 26.70,6.84">
        <request index="0" response="110000" foes="110010" cont="0"/>
        <request index="1" response="110001" foes="110001" cont="0"/>
        <request index="2" response="100000" foes="100000" cont="1"/>
        <request index="3" response="100000" foes="100000" cont="1"/>
        <request index="4" response="000000" foes="000011" cont="0"/>
        <request index="5" response="000000" foes="001111" cont="0"/>
    </junction>
    <junction id="RN" type="priority" x="0.00" y="20.00" incLanes="N2RN_0 N2RN_1 N2RN_2 RE2RN_0 RE2RN_1 :RN_w1_0" intLanes=":RN_0_0 :RN_0_1 :RN_5_0 :RN_5_1 :RN_4_0 :RN_c0_0" shape="-6.80,27.16 6.80,27.16 6.95,26.28 7.15,25.91 7.42,25.59 7.77,25.33 8.19,25.11 7.29,18.45 4.86,19.29 2.43,19.79 0.00,19.96 -2.43,19.79 -4.86,19.29 -7.29,18.45 -8.19,25.11 -7.42,25.59 -7.15,25.91 -6.95,26.28 -6.84,26.70">
        <request index="0" response="110000" foes="110010" cont="0"/>
        <request index="1" response="110001" foes="110001" cont="0"/>
        <request index="2" response="100000" foes="100000" cont="1"/>
        <request index="3" response="100000" foes="100000" cont="1"/>
        <request index="4" response="000000" foes="000011" cont="0"/>
        <request index="5" response="000000" foes="001111" cont="0"/>
    </junction>
    <junction id="RS" type="priority" x="0.00" y="-20.00" incLanes="S2RS_0 S2RS_1 S2RS_2 RW2RS_0 RW2RS_1 :RS_w1_0" intLanes=":RS_0_0 :RS_0_1 :RS_5_0 :RS_5_1 :RS_4_0 :RS_c0_0" shape="7.29,-18.45 8.19,-25.11 7.42,-25.59 7.15,-25.91 6.95,-26.28 6.84,-26.70 6.80,-27.16 -6.80,-27.16 -6.95,-26.28 -7.15,-25.91 -7.42,-25.59 -7.77,-25.33 -8.19,-25.11 -7.29,-18.45 -4.86,-19.29 -2.43,-19.79 -0.00,-19.96 2.43,-19.79 4.86,-19.29">
        <request index="0" response="110000" foes="110010" cont="0"/>
        <request index="1" response="110001" foes="110001" cont="0"/>
        <request index="2" response="100000" foes="100000" cont="1"/>
        <request index="3" response="100000" foes="100000" cont="1"/>
        <request index="4" response="000000" foes="000011" cont="0"/>
        <request index="5" response="000000" foes="001111" cont="0"/>
    </junction>
    <junction id="RW" type="priority" x="-20.00" y="0.00" incLanes="RN2RW_0 RN2RW_1 W2RW_0 W2RW_1 W2RW_2 :RW_w0_0" intLanes=":RW_5_0 :RW_5_1 :RW_2_0 :RW_3_0 :RW_3_1 :RW_c0_0" shape="-25.11,8.19 -18.45,7.29 -19.29,4.86 -19.79,2.43 -19.96,0.00 -19.79,-2.43 -19.29,-4.86 -18.45,-7.29 -25.11,-8.19 -25.59,-7.42 -25.91,-7.15 -26.28,-6.95 -26.70,-6.84 -27.16,-6.80 -27.16,6.80 -26.28,6.95 -25.91,7.15 -25.59,7.42 -25.33,7.77">
        <request index="0" response="100000" foes="100000" cont="1"/>
        <request index="1" response="100000" foes="100000" cont="1"/>
        <request index="2" response="000000" foes="011000" cont="0"/>
        <request index="3" response="100100" foes="110100" cont="0"/>
        <request index="4" response="101100" foes="101100" cont="0"/>
        <request index="5" response="000000" foes="011011" cont="0"/>
    </junction>
    <junction id="S" type="dead_end" x="0.00" y="-120.00" incLanes="RS2S_0 RS2S_1 RS2S_2" intLanes="" shape="0.00,-120.00 -6.80,-120.00 0.00,-120.00"/>
    <junction id="W" type="dead_end" x="-120.00" y="0.00" incLanes="RW2W_0 RW2W_1 RW2W_2" intLanes="" shape="-120.00,0.00 -120.00,6.80 -120.00,0.00"/>

    <junction id=":RE_5_0" type="internal" x="23.16" y="-6.29" incLanes=":RE_2_0" intLanes=":RE_c0_0"/>
    <junction id=":RE_5_1" type="internal" x="23.16" y="-3.66" incLanes=":RE_2_1" intLanes=":RE_c0_0"/>
    <junction id=":RN_5_0" type="internal" x="6.29" y="23.16" incLanes=":RN_2_0" intLanes=":RN_c0_0"/>
    <junction id=":RN_5_1" type="internal" x="3.66" y="23.16" incLanes=":RN_2_1" intLanes=":RN_c0_0"/>
    <junction id=":RS_5_0" type="internal" x="-6.29" y="-23.16" incLanes=":RS_2_0" intLanes=":RS_c0_0"/>
    <junction id=":RS_5_1" type="internal" x="-3.66" y="-23.16" incLanes=":RS_2_1" intLanes=":RS_c0_0"/>
    <junction id=":RW_5_0" type="internal" x="-23.16" y="6.29" incLanes=":RW_0_0" intLanes=":RW_c0_0"/>
    <junction id=":RW_5_1" type="internal" x="-23.16" y="3.66" incLanes=":RW_0_1" intLanes=":RW_c0_0"/>

    <connection from="E2RE" to="RE2RN" fromLane="1" toLane="1" via=":RE_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="E2RE" to="RE2RN" fromLane="2" toLane="1" via=":RE_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="N2RN" to="RN2RW" fromLane="1" toLane="1" via=":RN_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="N2RN" to="RN2RW" fromLane="2" toLane="1" via=":RN_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="RE2RN" to="RN2N" fromLane="1" toLane="1" via=":RN_2_0" dir="r" state="m"/>
    <connection from="RE2RN" to="RN2N" fromLane="1" toLane="2" via=":RN_2_1" dir="r" state="m"/>
    <connection from="RE2RN" to="RN2RW" fromLane="1" toLane="1" via=":RN_4_0" dir="s" state="M"/>
    <connection from="RN2RW" to="RW2W" fromLane="1" toLane="1" via=":RW_0_0" dir="r" state="m"/>
    <connection from="RN2RW" to="RW2W" fromLane="1" toLane="2" via=":RW_0_1" dir="r" state="m"/>
    <connection from="RN2RW" to="RW2RS" fromLane="1" toLane="1" via=":RW_2_0" dir="s" state="M"/>
    <connection from="RS2RE" to="RE2E" fromLane="1" toLane="1" via=":RE_2_0" dir="r" state="m"/>
    <connection from="RS2RE" to="RE2E" fromLane="1" toLane="2" via=":RE_2_1" dir="r" state="m"/>
    <connection from="RS2RE" to="RE2RN" fromLane="1" toLane="1" via=":RE_4_0" dir="s" state="M"/>
    <connection from="RW2RS" to="RS2S" fromLane="1" toLane="1" via=":RS_2_0" dir="r" state="m"/>
    <connection from="RW2RS" to="RS2S" fromLane="1" toLane="2" via=":RS_2_1" dir="r" state="m"/>
    <connection from="RW2RS" to="RS2RE" fromLane="1" toLane="1" via=":RS_4_0" dir="s" state="M"/>
    <connection from="S2RS" to="RS2RE" fromLane="1" toLane="1" via=":RS_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="S2RS" to="RS2RE" fromLane="2" toLane="1" via=":RS_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="W2RW" to="RW2RS" fromLane="1" toLane="1" via=":RW_3_0" dir="r" state="m" visibility="9.00"/>
    <connection from="W2RW" to="RW2RS" fromLane="2" toLane="1" via=":RW_3_1" dir="r" state="m" visibility="9.00"/>

    <connection from=":RE_0" to="RE2RN" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":RE_0" to="RE2RN" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":RE_2" to="RE2E" fromLane="0" toLane="1" via=":RE_5_0" dir="r" state="m"/>
    <connection from=":RE_5" to="RE2E" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":RE_2" to="RE2E" fromLane="1" toLane="2" via=":RE_5_1" dir="r" state="m"/>
    <connection from=":RE_5" to="RE2E" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":RE_4" to="RE2RN" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":RN_0" to="RN2RW" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":RN_0" to="RN2RW" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":RN_2" to="RN2N" fromLane="0" toLane="1" via=":RN_5_0" dir="r" state="m"/>
    <connection from=":RN_5" to="RN2N" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":RN_2" to="RN2N" fromLane="1" toLane="2" via=":RN_5_1" dir="r" state="m"/>
    <connection from=":RN_5" to="RN2N" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":RN_4" to="RN2RW" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":RS_0" to="RS2RE" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":RS_0" to="RS2RE" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":RS_2" to="RS2S" fromLane="0" toLane="1" via=":RS_5_0" dir="r" state="m"/>
    <connection from=":RS_5" to="RS2S" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":RS_2" to="RS2S" fromLane="1" toLane="2" via=":RS_5_1" dir="r" state="m"/>
    <connection from=":RS_5" to="RS2S" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":RS_4" to="RS2RE" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":RW_0" to="RW2W" fromLane="0" toLane="1" via=":RW_5_0" dir="r" state="m"/>
    <connection from=":RW_5" to="RW2W" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":RW_0" to="RW2W" fromLane="1" toLane="2" via=":RW_5_1" dir="r" state="m"/>
    <connection from=":RW_5" to="RW2W" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":RW_2" to="RW2RS" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":RW_3" to="RW2RS" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":RW_3" to="RW2RS" fromLane="1" toLane="1" dir="r" state="M"/>

    <connection from=":E_w0" to="E2RE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RE2E" to=":E_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":N_w0" to="N2RN" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RN2N" to=":N_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RE_c0" to=":RE_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RE_w0" to="RE2RN" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E2RE" to=":RE_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RE_w1" to=":RE_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RE_w1" to="RE2E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RS2RE" to=":RE_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RN_c0" to=":RN_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RN_w0" to="RN2RW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="N2RN" to=":RN_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RN_w1" to=":RN_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RN_w1" to="RN2N" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RE2RN" to=":RN_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RS_c0" to=":RS_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RS_w0" to="RS2RE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="S2RS" to=":RS_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RS_w1" to=":RS_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RS_w1" to="RS2S" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RW2RS" to=":RS_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RW_c0" to=":RW_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RW_w0" to=":RW_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RW_w0" to="RW2W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RN2RW" to=":RW_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RW_w1" to="RW2RS" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="W2RW" to=":RW_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":S_w0" to="S2RS" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RS2S" to=":S_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":W_w0" to="W2RW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RW2W" to=":W_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <roundabout nodes="RE RN RS RW" edges="RE2RN RN2RW RS2RE RW2RS"/>

</net>
