<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12T05:00:41.090726+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="tjunction.nod.xml"/>
        <edge-files value="tjunction.edg.xml"/>
        <type-files value="tjunction.typ.xml"/>
    </input>

    <output>
        <output-file value="tjunction.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-120.00,-100.00,120.00,0.00" origBoundary="-120.00,-100.00,120.00,0.00" projParameter="!"/>

    <type id="main" priority="3" numLanes="1" speed="11.11" width="3.30" sidewalkWidth="2.00" bikeLaneWidth="1.50"/>
    <type id="side" priority="1" numLanes="1" speed="8.33" width="3.20" sidewalkWidth="2.00"/>

    <edge id=":C_0" function="internal">
        <lane id=":C_0_0" index="0" allow="bicycle" speed="11.11" length="13.40" width="1.50" shape="6.70,4.05 -6.70,4.05"/>
        <lane id=":C_0_1" index="1" disallow="pedestrian bicycle" speed="11.11" length="13.40" width="3.30" shape="6.70,1.65 -6.70,1.65"/>
    </edge>
    <edge id=":C_2" function="internal">
        <lane id=":C_2_0" index="0" disallow="pedestrian bicycle" speed="8.15" length="3.68" width="3.20" shape="6.70,1.65 3.07,1.03"/>
    </edge>
    <edge id=":C_11" function="internal">
        <lane id=":C_11_0" index="0" disallow="pedestrian bicycle" speed="8.15" length="11.06" width="3.20" shape="3.07,1.03 0.48,-0.84 -1.08,-3.95 -1.60,-8.30"/>
    </edge>
    <edge id=":C_3" function="internal">
        <lane id=":C_3_0" index="0" allow="bicycle" speed="5.76" length="6.85" width="1.50" shape="2.45,-8.30 2.72,-6.44 3.51,-5.11 4.84,-4.32 6.70,-4.05"/>
        <lane id=":C_3_1" index="1" disallow="pedestrian bicycle" speed="6.66" length="9.51" width="3.30" shape="1.60,-8.30 1.92,-5.39 2.88,-3.31 4.47,-2.07 6.70,-1.65"/>
    </edge>
    <edge id=":C_5" function="internal">
        <lane id=":C_5_0" index="0" allow="bicycle" speed="8.50" length="16.16" width="1.50" shape="0.75,-8.30 0.28,-2.90 -1.11,0.96 -3.44,3.28 -6.70,4.05"/>
        <lane id=":C_5_1" index="1" disallow="pedestrian bicycle" speed="8.14" length="14.74" width="3.30" shape="1.60,-8.30 1.08,-3.95 -0.48,-0.84 -3.07,1.03 -6.70,1.65"/>
    </edge>
    <edge id=":C_7" function="internal">
        <lane id=":C_7_0" index="0" allow="bicycle" speed="5.56" length="1.77" width="1.50" shape="-6.70,-4.05 -4.95,-4.30"/>
    </edge>
    <edge id=":C_8" function="internal">
        <lane id=":C_8_0" index="0" allow="bicycle" speed="11.11" length="13.40" width="1.50" shape="-6.70,-4.05 6.70,-4.05"/>
    </edge>
    <edge id=":C_9" function="internal">
        <lane id=":C_9_0" index="0" disallow="pedestrian bicycle" speed="6.67" length="4.65" width="3.20" shape="-6.70,-1.65 -4.47,-2.07 -2.87,-3.31 -2.73,-3.63"/>
    </edge>
    <edge id=":C_10" function="internal">
        <lane id=":C_10_0" index="0" disallow="pedestrian bicycle" speed="11.11" length="13.40" width="3.30" shape="-6.70,-1.65 6.70,-1.65"/>
    </edge>
    <edge id=":C_12" function="internal">
        <lane id=":C_12_0" index="0" allow="bicycle" speed="5.56" length="5.09" width="1.50" shape="-4.95,-4.30 -4.84,-4.32 -3.51,-5.11 -2.72,-6.44 -2.45,-8.30"/>
    </edge>
    <edge id=":C_13" function="internal">
        <lane id=":C_13_0" index="0" disallow="pedestrian bicycle" speed="6.67" length="4.86" width="3.20" shape="-2.73,-3.63 -1.92,-5.39 -1.60,-8.30"/>
    </edge>
    <edge id=":C_c0" function="crossing" crossingEdges="C2E E2C">
        <lane id=":C_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="4.70,-4.80 4.70,4.80" outlineShape="6.70,-4.90 6.70,4.90 2.70,4.80 2.70,-4.80 3.37,-7.02 3.59,-6.36 4.08,-5.67 4.76,-5.19 5.63,-4.90"/>
    </edge>
    <edge id=":C_c1" function="crossing" crossingEdges="C2S S2C">
        <lane id=":C_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-3.20,-6.30 3.20,-6.30" outlineShape="-3.20,-8.30 3.30,-8.30 3.20,-8.30 3.30,-7.23 3.59,-6.36 4.08,-5.67 4.76,-5.19 5.42,-4.97 3.20,-4.30 -3.20,-4.30 -5.42,-4.97 -4.76,-5.19 -4.08,-5.68 -3.59,-6.36 -3.30,-7.23"/>
    </edge>
    <edge id=":C_c2" function="crossing" crossingEdges="C2W W2C">
        <lane id=":C_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="-4.70,4.80 -4.70,-4.80" outlineShape="-6.70,4.90 -6.70,-4.90 -5.63,-4.90 -4.76,-5.19 -4.08,-5.68 -3.59,-6.36 -3.37,-7.02 -2.70,-4.80 -2.70,4.80"/>
    </edge>
    <edge id=":C_w0" function="walkingarea">
        <lane id=":C_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.36" width="4.00" shape="-2.70,4.80 -6.70,4.80 -6.70,6.80 6.70,6.80 6.70,4.80 2.70,4.80"/>
    </edge>
    <edge id=":C_w1" function="walkingarea">
        <lane id=":C_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.87" width="4.00" shape="6.70,-4.80 6.70,-6.80 5.20,-8.30 3.20,-8.30 3.30,-7.23 3.59,-6.36 4.08,-5.67 4.76,-5.19 5.63,-4.90"/>
    </edge>
    <edge id=":C_w2" function="walkingarea">
        <lane id=":C_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.87" width="4.00" shape="-3.20,-8.30 -5.20,-8.30 -6.70,-6.80 -6.70,-4.80 -5.63,-4.90 -4.76,-5.19 -4.08,-5.68 -3.59,-6.36 -3.30,-7.23"/>
    </edge>
    <edge id=":E_w0" function="walkingarea">
        <lane id=":E_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="120.00,4.80 120.00,6.80 120.00,-6.80 120.00,-4.80"/>
    </edge>
    <edge id=":S_w0" function="walkingarea">
        <lane id=":S_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="3.20,-100.00 5.20,-100.00 -5.20,-100.00 -3.20,-100.00"/>
    </edge>
    <edge id=":W_w0" function="walkingarea">
        <lane id=":W_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="-120.00,-4.80 -120.00,-6.80 -120.00,6.80 -120.00,4.80"/>
    </edge>

    <edge id="C2E" from="C" to="E" priority="3" type="main">
        <lane id="C2E_0" index="0" allow="pedestrian" speed="11.11" length="113.30" width="2.00" shape="6.70,-5.80 120.00,-5.80"/>
        <lane id="C2E_1" index="1" allow="bicycle" speed="11.11" length="113.30" width="1.50" shape="6.70,-4.05 120.00,-4.05"/>
        <lane id="C2E_2" index="2" disallow="pedestrian bicycle" speed="11.11" length="113.30" width="3.30" shape="6.70,-1.65 120.00,-1.65"/>
    </edge>
    <edge id="C2S" from="C" to="S" priority="1" type="side">
        <lane id="C2S_0" index="0" allow="pedestrian" speed="8.33" length="91.70" width="2.00" shape="-4.20,-8.30 -4.20,-100.00"/>
        <lane id="C2S_1" index="1" disallow="pedestrian" speed="8.33" length="91.70" width="3.20" shape="-1.60,-8.30 -1.60,-100.00"/>
    </edge>
    <edge id="C2W" from="C" to="W" priority="3" type="main">
        <lane id="C2W_0" index="0" allow="pedestrian" speed="11.11" length="113.30" width="2.00" shape="-6.70,5.80 -120.00,5.80"/>
        <lane id="C2W_1" index="1" allow="bicycle" speed="11.11" length="113.30" width="1.50" shape="-6.70,4.05 -120.00,4.05"/>
        <lane id="C2W_2" index="2" disallow="pedestrian bicycle" speed="11.11" length="113.30" width="3.30" shape="-6.70,1.65 -120.00,1.65"/>
    </edge>
    <edge id="E2C" from="E" to="C" priority="3" type="main">
        <lane id="E2C_0" index="0" allow="pedestrian" speed="11.11" length="113.30" width="2.00" shape="120.00,5.80 6.70,5.80"/>
        <lane id="E2C_1" index="1" allow="bicycle" speed="11.11" length="113.30" width="1.50" shape="120.00,4.05 6.70,4.05"/>
        <lane id="E2C_2" index="2" disallow="pedestrian bicycle" speed="11.11" length="113.30" width="3.30" shape="120.00,1.65 6.70,1.65"/>
    </edge>
    <edge id="S2C" from="S" to="C" priority="1" type="side">
        <lane id="S2C_0" index="0" allow="pedestrian" speed="8.33" length="91.70" width="2.00" shape="4.20,-100.00 4.20,-8.30"/>
        <lane id="S2C_1" index="1" disallow="pedestrian" speed="8.33" length="91.70" width="3.20" shape="1.60,-100.00 1.60,-8.30"/>
    </edge>
    <edge id="W2C" from="W" to="C" priority="3" type="main">
        <lane id="W2C_0" index="0" allow="pedestrian" speed="11.11" length="113.30" width="2.00" shape="-120.00,-5.80 -6.70,-5.80"/>
        <lane id="W2C_1" index="1" allow="bicycle" speed="11.11" length="113.30" width="1.50" shape="-120.00,-4.05 -6.70,-4.05"/>
        <lane id="W2C_2" index="2" disallow="pedestrian bicycle" speed="11.11" length="113.30" width="3.30" shape="-120.00,-1.65 -6.70,-1.65"/>
    </edge>

    <junction id="C" type="priority" x="0.00" y="0.00" incLanes="E2C_0 E2C_1 E2C_2 S2C_0 S2C_1 W2C_0 W2C_1 W2C_2 :C_w1_0 :C_w2_0 :C_w0_0" intLanes=":C_0_0 :C_0_1 :C_11_0 :C_3_0 :C_3_1 :C_5_0 :C_5_1 :C_12_0 :C_8_0 :C_13_0 :C_10_0 :C_c0_0 :C_c1_0 :C_c2_0" shape="6.70,6.80 6.70,-6.80 5.87,-6.97 5.58,-7.17 5.37,-7.47 5.24,-7.84 5.20,-8.30 -5.20,-8.30 -5.37,-7.47 -5.58,-7.17 -5.87,-6.97 -6.24,-6.84 -6.70,-6.80 -6.70,6.80">
        <request index="0"  response="00000000000000" foes="10100000100000" cont="0"/>
        <request index="1"  response="00000000000000" foes="10100001100000" cont="0"/>
        <request index="2"  response="01011110000000" foes="01111111100000" cont="1"/>
        <request index="3"  response="00100100000000" foes="01100100000000" cont="0"/>
        <request index="4"  response="00110100000000" foes="01110100000000" cont="0"/>
        <request index="5"  response="10010100000111" foes="11010100000111" cont="0"/>
        <request index="6"  response="10010100000110" foes="11010100000110" cont="0"/>
        <request index="7"  response="01000000000000" foes="11001000000100" cont="1"/>
        <request index="8"  response="00000000000000" foes="10101001111100" cont="0"/>
        <request index="9"  response="01000110000000" foes="11000110000100" cont="1"/>
        <request index="10" response="00000000000000" foes="10100001110100" cont="0"/>
        <request index="11" response="00010100000111" foes="00010100011111" cont="0"/>
        <request index="12" response="00000001111000" foes="00001011111100" cont="0"/>
        <request index="13" response="00011110000011" foes="00011111100011" cont="0"/>
    </junction>
    <junction id="E" type="dead_end" x="120.00" y="0.00" incLanes="C2E_0 C2E_1 C2E_2" intLanes="" shape="120.00,0.00 120.00,-6.80 120.00,0.00"/>
    <junction id="S" type="dead_end" x="0.00" y="-100.00" incLanes="C2S_0 C2S_1" intLanes="" shape="0.00,-100.00 -5.20,-100.00 0.00,-100.00"/>
    <junction id="W" type="dead_end" x="-120.00" y="0.00" incLanes="C2W_0 C2W_1 C2W_2" intLanes="" shape="-120.00,0.00 -120.00,6.80 -120.00,0.00"/>

    <junction id=":C_11_0" type="internal" x="3.07" y="1.03" incLanes=":C_2_0 W2C_1 W2C_2" intLanes=":C_5_0 :C_5_1 :C_7_0 :C_8_0 :C_9_0 :C_10_0 :C_c0_0 :C_c1_0"/>
    <junction id=":C_12_0" type="internal" x="-4.95" y="-4.30" incLanes=":C_7_0" intLanes=":C_2_0 :C_9_0 :C_c1_0 :C_c2_0"/>
    <junction id=":C_13_0" type="internal" x="-2.73" y="-3.63" incLanes=":C_9_0 W2C_1" intLanes=":C_2_0 :C_7_0 :C_8_0 :C_c1_0 :C_c2_0"/>

    <connection from="E2C" to="C2W" fromLane="1" toLane="1" via=":C_0_0" dir="s" state="M"/>
    <connection from="E2C" to="C2W" fromLane="2" toLane="2" via=":C_0_1" dir="s" state="M"/>
    <connection from="E2C" to="C2S" fromLane="2" toLane="1" via=":C_2_0" dir="l" state="m"/>
    <connection from="S2C" to="C2E" fromLane="1" toLane="1" via=":C_3_0" dir="r" state="m"/>
    <connection from="S2C" to="C2E" fromLane="1" toLane="2" via=":C_3_1" dir="r" state="m"/>
    <connection from="S2C" to="C2W" fromLane="1" toLane="1" via=":C_5_0" dir="l" state="m"/>
    <connection from="S2C" to="C2W" fromLane="1" toLane="2" via=":C_5_1" dir="l" state="m"/>
    <connection from="W2C" to="C2S" fromLane="1" toLane="1" via=":C_7_0" dir="r" state="m"/>
    <connection from="W2C" to="C2E" fromLane="1" toLane="1" via=":C_8_0" dir="s" state="M"/>
    <connection from="W2C" to="C2S" fromLane="2" toLane="1" via=":C_9_0" dir="r" state="m"/>
    <connection from="W2C" to="C2E" fromLane="2" toLane="2" via=":C_10_0" dir="s" state="M"/>

    <connection from=":C_0" to="C2W" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C_0" to="C2W" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C_2" to="C2S" fromLane="0" toLane="1" via=":C_11_0" dir="l" state="m"/>
    <connection from=":C_11" to="C2S" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C_3" to="C2E" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C_3" to="C2E" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":C_5" to="C2W" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C_5" to="C2W" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":C_7" to="C2S" fromLane="0" toLane="1" via=":C_12_0" dir="r" state="m"/>
    <connection from=":C_12" to="C2S" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C_8" to="C2E" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C_9" to="C2S" fromLane="0" toLane="1" via=":C_13_0" dir="r" state="m"/>
    <connection from=":C_13" to="C2S" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C_10" to="C2E" fromLane="0" toLane="2" dir="s" state="M"/>

    <connection from=":C_c0" to=":C_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_c1" to=":C_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_c2" to=":C_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_w0" to=":C_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C_w0" to="C2W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E2C" to=":C_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_w1" to=":C_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C_w1" to="C2E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="S2C" to=":C_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_w2" to=":C_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C_w2" to="C2S" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="W2C" to=":C_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E_w0" to="E2C" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2E" to=":E_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":S_w0" to="S2C" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2S" to=":S_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":W_w0" to="W2C" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2W" to=":W_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
