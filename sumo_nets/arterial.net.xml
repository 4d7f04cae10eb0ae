<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12T05:00:40.798119+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="arterial.nod.xml"/>
        <edge-files value="arterial.edg.xml"/>
        <type-files value="arterial.typ.xml"/>
    </input>

    <output>
        <output-file value="arterial.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-150.00,-100.00,550.00,100.00" origBoundary="-150.00,-100.00,550.00,100.00" projParameter="!"/>

    <type id="main" priority="3" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.50" bikeLaneWidth="1.50"/>
    <type id="side" priority="1" numLanes="1" speed="8.33" width="3.20" sidewalkWidth="2.00"/>

    <edge id=":E_w0" function="walkingarea">
        <lane id=":E_w0_0" index="0" allow="pedestrian" speed="2.78" length="18.30" width="2.50" shape="550.00,7.90 550.00,10.40 550.00,-10.40 550.00,-7.90"/>
    </edge>
    <edge id=":J0_0" function="internal">
        <lane id=":J0_0_0" index="0" allow="bicycle" speed="5.91" length="1.97" width="1.50" shape="-2.45,11.90 -2.70,9.94"/>
        <lane id=":J0_0_1" index="1" disallow="pedestrian bicycle" speed="6.78" length="5.10" width="3.20" shape="-1.60,11.90 -1.92,8.79 -2.70,6.98"/>
    </edge>
    <edge id=":J0_2" function="internal">
        <lane id=":J0_2_0" index="0" disallow="pedestrian" speed="8.33" length="23.80" width="3.20" shape="-1.60,11.90 -1.60,-11.90"/>
    </edge>
    <edge id=":J0_3" function="internal">
        <lane id=":J0_3_0" index="0" allow="bicycle" speed="9.68" length="6.31" width="1.50" shape="-0.75,11.90 -0.11,6.05 -0.00,5.64"/>
        <lane id=":J0_3_1" index="1" disallow="pedestrian bicycle" speed="8.89" length="6.37" width="3.20" shape="-1.60,11.90 -1.08,5.99 -0.93,5.58"/>
    </edge>
    <edge id=":J0_22" function="internal">
        <lane id=":J0_22_0" index="0" allow="bicycle" speed="5.91" length="5.29" width="1.50" shape="-2.70,9.94 -2.72,9.82 -3.51,8.34 -4.84,7.45 -6.70,7.15"/>
        <lane id=":J0_22_1" index="1" disallow="pedestrian bicycle" speed="6.78" length="4.79" width="3.20" shape="-2.70,6.98 -2.88,6.57 -4.47,5.24 -6.70,4.80"/>
    </edge>
    <edge id=":J0_23" function="internal">
        <lane id=":J0_23_0" index="0" allow="bicycle" speed="9.68" length="14.93" width="1.50" shape="-0.00,5.64 1.58,-0.18 3.96,-5.13 6.70,-7.15"/>
        <lane id=":J0_23_1" index="1" disallow="pedestrian bicycle" speed="8.89" length="11.41" width="3.20" shape="-0.93,5.58 0.48,1.78 3.07,-0.76 6.70,-1.60"/>
    </edge>
    <edge id=":J0_5" function="internal">
        <lane id=":J0_5_0" index="0" allow="bicycle" speed="5.71" length="2.70" width="1.50" shape="6.70,7.15 4.84,7.45 4.16,7.90"/>
    </edge>
    <edge id=":J0_6" function="internal">
        <lane id=":J0_6_0" index="0" allow="bicycle" speed="13.89" length="13.40" width="1.50" shape="6.70,7.15 -6.70,7.15"/>
    </edge>
    <edge id=":J0_7" function="internal">
        <lane id=":J0_7_0" index="0" disallow="pedestrian bicycle" speed="6.78" length="4.35" width="3.20" shape="6.70,4.80 4.47,5.24 2.88,6.58"/>
    </edge>
    <edge id=":J0_8" function="internal">
        <lane id=":J0_8_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="13.40" width="3.20" shape="6.70,4.80 -6.70,4.80"/>
        <lane id=":J0_8_1" index="1" disallow="pedestrian bicycle" speed="13.89" length="13.40" width="3.20" shape="6.70,1.60 -6.70,1.60"/>
    </edge>
    <edge id=":J0_10" function="internal">
        <lane id=":J0_10_0" index="0" disallow="pedestrian bicycle" speed="8.89" length="3.20" width="3.20" shape="6.70,1.60 3.59,0.88"/>
    </edge>
    <edge id=":J0_24" function="internal">
        <lane id=":J0_24_0" index="0" allow="bicycle" speed="5.71" length="4.57" width="1.50" shape="4.16,7.90 3.51,8.34 2.72,9.82 2.45,11.90"/>
    </edge>
    <edge id=":J0_25" function="internal">
        <lane id=":J0_25_0" index="0" disallow="pedestrian bicycle" speed="6.78" length="5.54" width="3.20" shape="2.88,6.58 1.92,8.79 1.60,11.90"/>
    </edge>
    <edge id=":J0_26" function="internal">
        <lane id=":J0_26_0" index="0" disallow="pedestrian bicycle" speed="8.89" length="14.58" width="3.20" shape="3.59,0.88 3.07,0.76 0.48,-1.77 -1.08,-5.99 -1.60,-11.90"/>
    </edge>
    <edge id=":J0_11" function="internal">
        <lane id=":J0_11_0" index="0" allow="bicycle" speed="5.91" length="1.97" width="1.50" shape="2.45,-11.90 2.70,-9.94"/>
        <lane id=":J0_11_1" index="1" disallow="pedestrian bicycle" speed="6.78" length="5.10" width="3.20" shape="1.60,-11.90 1.92,-8.79 2.70,-6.98"/>
    </edge>
    <edge id=":J0_13" function="internal">
        <lane id=":J0_13_0" index="0" disallow="pedestrian" speed="8.33" length="23.80" width="3.20" shape="1.60,-11.90 1.60,11.90"/>
    </edge>
    <edge id=":J0_14" function="internal">
        <lane id=":J0_14_0" index="0" allow="bicycle" speed="9.68" length="6.31" width="1.50" shape="0.75,-11.90 0.11,-6.05 0.00,-5.64"/>
        <lane id=":J0_14_1" index="1" disallow="pedestrian bicycle" speed="8.89" length="6.37" width="3.20" shape="1.60,-11.90 1.08,-5.99 0.93,-5.58"/>
    </edge>
    <edge id=":J0_27" function="internal">
        <lane id=":J0_27_0" index="0" allow="bicycle" speed="5.91" length="5.29" width="1.50" shape="2.70,-9.94 2.72,-9.82 3.51,-8.34 4.84,-7.45 6.70,-7.15"/>
        <lane id=":J0_27_1" index="1" disallow="pedestrian bicycle" speed="6.78" length="4.79" width="3.20" shape="2.70,-6.98 2.88,-6.57 4.47,-5.24 6.70,-4.80"/>
    </edge>
    <edge id=":J0_28" function="internal">
        <lane id=":J0_28_0" index="0" allow="bicycle" speed="9.68" length="14.93" width="1.50" shape="0.00,-5.64 -1.58,0.18 -3.96,5.13 -6.70,7.15"/>
        <lane id=":J0_28_1" index="1" disallow="pedestrian bicycle" speed="8.89" length="11.41" width="3.20" shape="0.93,-5.58 -0.48,-1.77 -3.07,0.76 -6.70,1.60"/>
    </edge>
    <edge id=":J0_16" function="internal">
        <lane id=":J0_16_0" index="0" allow="bicycle" speed="5.71" length="2.70" width="1.50" shape="-6.70,-7.15 -4.84,-7.45 -4.16,-7.90"/>
    </edge>
    <edge id=":J0_17" function="internal">
        <lane id=":J0_17_0" index="0" allow="bicycle" speed="13.89" length="13.40" width="1.50" shape="-6.70,-7.15 6.70,-7.15"/>
    </edge>
    <edge id=":J0_18" function="internal">
        <lane id=":J0_18_0" index="0" disallow="pedestrian bicycle" speed="6.78" length="4.35" width="3.20" shape="-6.70,-4.80 -4.47,-5.24 -2.87,-6.58"/>
    </edge>
    <edge id=":J0_19" function="internal">
        <lane id=":J0_19_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="13.40" width="3.20" shape="-6.70,-4.80 6.70,-4.80"/>
        <lane id=":J0_19_1" index="1" disallow="pedestrian bicycle" speed="13.89" length="13.40" width="3.20" shape="-6.70,-1.60 6.70,-1.60"/>
    </edge>
    <edge id=":J0_21" function="internal">
        <lane id=":J0_21_0" index="0" disallow="pedestrian bicycle" speed="8.89" length="3.20" width="3.20" shape="-6.70,-1.60 -3.59,-0.88"/>
    </edge>
    <edge id=":J0_29" function="internal">
        <lane id=":J0_29_0" index="0" allow="bicycle" speed="5.71" length="4.57" width="1.50" shape="-4.16,-7.90 -3.51,-8.34 -2.72,-9.82 -2.45,-11.90"/>
    </edge>
    <edge id=":J0_30" function="internal">
        <lane id=":J0_30_0" index="0" disallow="pedestrian bicycle" speed="6.78" length="5.54" width="3.20" shape="-2.87,-6.58 -1.92,-8.79 -1.60,-11.90"/>
    </edge>
    <edge id=":J0_31" function="internal">
        <lane id=":J0_31_0" index="0" disallow="pedestrian bicycle" speed="8.89" length="14.58" width="3.20" shape="-3.59,-0.88 -3.07,-0.76 -0.48,1.77 1.08,5.99 1.60,11.90"/>
    </edge>
    <edge id=":J0_c0" function="crossing" crossingEdges="J02J0N J0N2J0">
        <lane id=":J0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,9.90 -3.20,9.90" outlineShape="3.20,11.90 -3.20,11.90 -3.30,10.68 -3.59,9.68 -4.08,8.90 -4.76,8.34 -5.29,8.14 -3.20,7.90 3.20,7.90 5.29,8.14 4.76,8.34 4.07,8.90 3.59,9.68 3.30,10.68"/>
    </edge>
    <edge id=":J0_c1" function="crossing" crossingEdges="J02J1 J12J0">
        <lane id=":J0_c1_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="4.00" shape="4.70,-7.90 4.70,7.90" outlineShape="6.70,-8.00 6.70,8.00 5.63,8.01 4.76,8.34 4.07,8.90 3.59,9.68 3.46,10.12 2.70,7.90 2.70,-7.90 3.46,-10.12 3.59,-9.68 4.08,-8.90 4.76,-8.34 5.63,-8.01"/>
    </edge>
    <edge id=":J0_c2" function="crossing" crossingEdges="J02J0S J0S2J0">
        <lane id=":J0_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-3.20,-9.90 3.20,-9.90" outlineShape="-3.20,-11.90 3.20,-11.90 3.30,-10.68 3.59,-9.68 4.08,-8.90 4.76,-8.34 5.29,-8.14 3.20,-7.90 -3.20,-7.90 -5.29,-8.14 -4.76,-8.34 -4.07,-8.90 -3.59,-9.68 -3.30,-10.68"/>
    </edge>
    <edge id=":J0_c3" function="crossing" crossingEdges="J02W W2J0">
        <lane id=":J0_c3_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="4.00" shape="-4.70,7.90 -4.70,-7.90" outlineShape="-6.70,8.00 -6.70,-8.00 -5.63,-8.01 -4.76,-8.34 -4.07,-8.90 -3.59,-9.68 -3.46,-10.12 -2.70,-7.90 -2.70,7.90 -3.46,10.12 -3.59,9.68 -4.08,8.90 -4.76,8.34 -5.63,8.01"/>
    </edge>
    <edge id=":J0_w0" function="walkingarea">
        <lane id=":J0_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="-6.70,7.90 -6.70,10.40 -5.20,11.90 -3.20,11.90 -3.30,10.68 -3.59,9.68 -4.08,8.90 -4.76,8.34 -5.63,8.01"/>
    </edge>
    <edge id=":J0_w1" function="walkingarea">
        <lane id=":J0_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="3.20,11.90 5.20,11.90 6.70,10.40 6.70,7.90 5.63,8.01 4.76,8.34 4.07,8.90 3.59,9.68 3.30,10.68"/>
    </edge>
    <edge id=":J0_w2" function="walkingarea">
        <lane id=":J0_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="6.70,-7.90 6.70,-10.40 5.20,-11.90 3.20,-11.90 3.30,-10.68 3.59,-9.68 4.08,-8.90 4.76,-8.34 5.63,-8.01"/>
    </edge>
    <edge id=":J0_w3" function="walkingarea">
        <lane id=":J0_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="-3.20,-11.90 -5.20,-11.90 -6.70,-10.40 -6.70,-7.90 -5.63,-8.01 -4.76,-8.34 -4.07,-8.90 -3.59,-9.68 -3.30,-10.68"/>
    </edge>
    <edge id=":J0N_w0" function="walkingarea">
        <lane id=":J0N_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="-3.20,100.00 -5.20,100.00 5.20,100.00 3.20,100.00"/>
    </edge>
    <edge id=":J0S_w0" function="walkingarea">
        <lane id=":J0S_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="3.20,-100.00 5.20,-100.00 -5.20,-100.00 -3.20,-100.00"/>
    </edge>
    <edge id=":J1_0" function="internal">
        <lane id=":J1_0_0" index="0" allow="bicycle" speed="5.91" length="1.97" width="1.50" shape="197.55,11.90 197.30,9.94"/>
        <lane id=":J1_0_1" index="1" disallow="pedestrian bicycle" speed="6.78" length="5.10" width="3.20" shape="198.40,11.90 198.08,8.79 197.30,6.98"/>
    </edge>
    <edge id=":J1_2" function="internal">
        <lane id=":J1_2_0" index="0" disallow="pedestrian" speed="8.33" length="23.80" width="3.20" shape="198.40,11.90 198.40,-11.90"/>
    </edge>
    <edge id=":J1_3" function="internal">
        <lane id=":J1_3_0" index="0" allow="bicycle" speed="9.68" length="6.31" width="1.50" shape="199.25,11.90 199.89,6.05 200.00,5.64"/>
        <lane id=":J1_3_1" index="1" disallow="pedestrian bicycle" speed="8.89" length="6.37" width="3.20" shape="198.40,11.90 198.92,5.99 199.07,5.58"/>
    </edge>
    <edge id=":J1_22" function="internal">
        <lane id=":J1_22_0" index="0" allow="bicycle" speed="5.91" length="5.29" width="1.50" shape="197.30,9.94 197.28,9.82 196.49,8.34 195.16,7.45 193.30,7.15"/>
        <lane id=":J1_22_1" index="1" disallow="pedestrian bicycle" speed="6.78" length="4.79" width="3.20" shape="197.30,6.98 197.12,6.57 195.53,5.24 193.30,4.80"/>
    </edge>
    <edge id=":J1_23" function="internal">
        <lane id=":J1_23_0" index="0" allow="bicycle" speed="9.68" length="14.93" width="1.50" shape="200.00,5.64 201.58,-0.18 203.96,-5.13 206.70,-7.15"/>
        <lane id=":J1_23_1" index="1" disallow="pedestrian bicycle" speed="8.89" length="11.41" width="3.20" shape="199.07,5.58 200.48,1.78 203.07,-0.76 206.70,-1.60"/>
    </edge>
    <edge id=":J1_5" function="internal">
        <lane id=":J1_5_0" index="0" allow="bicycle" speed="5.71" length="2.70" width="1.50" shape="206.70,7.15 204.84,7.45 204.16,7.90"/>
    </edge>
    <edge id=":J1_6" function="internal">
        <lane id=":J1_6_0" index="0" allow="bicycle" speed="13.89" length="13.40" width="1.50" shape="206.70,7.15 193.30,7.15"/>
    </edge>
    <edge id=":J1_7" function="internal">
        <lane id=":J1_7_0" index="0" disallow="pedestrian bicycle" speed="6.78" length="4.35" width="3.20" shape="206.70,4.80 204.47,5.24 202.88,6.58"/>
    </edge>
    <edge id=":J1_8" function="internal">
        <lane id=":J1_8_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="13.40" width="3.20" shape="206.70,4.80 193.30,4.80"/>
        <lane id=":J1_8_1" index="1" disallow="pedestrian bicycle" speed="13.89" length="13.40" width="3.20" shape="206.70,1.60 193.30,1.60"/>
    </edge>
    <edge id=":J1_10" function="internal">
        <lane id=":J1_10_0" index="0" disallow="pedestrian bicycle" speed="8.89" length="3.20" width="3.20" shape="206.70,1.60 203.59,0.88"/>
    </edge>
    <edge id=":J1_24" function="internal">
        <lane id=":J1_24_0" index="0" allow="bicycle" speed="5.71" length="4.57" width="1.50" shape="204.16,7.90 203.51,8.34 202.72,9.82 202.45,11.90"/>
    </edge>
    <edge id=":J1_25" function="internal">
        <lane id=":J1_25_0" index="0" disallow="pedestrian bicycle" speed="6.78" length="5.54" width="3.20" shape="202.88,6.58 201.92,8.79 201.60,11.90"/>
    </edge>
    <edge id=":J1_26" function="internal">
        <lane id=":J1_26_0" index="0" disallow="pedestrian bicycle" speed="8.89" length="14.58" width="3.20" shape="203.59,0.88 203.07,0.76 200.47,-1.77 198.92,-5.99 198.40,-11.90"/>
    </edge>
    <edge id=":J1_11" function="internal">
        <lane id=":J1_11_0" index="0" allow="bicycle" speed="5.91" length="1.97" width="1.50" shape="202.45,-11.90 202.70,-9.94"/>
        <lane id=":J1_11_1" index="1" disallow="pedestrian bicycle" speed="6.78" length="5.10" width="3.20" shape="201.60,-11.90 201.92,-8.79 202.70,-6.98"/>
    </edge>
    <edge id=":J1_13" function="internal">
        <lane id=":J1_13_0" index="0" disallow="pedestrian" speed="8.33" length="23.80" width="3.20" shape="201.60,-11.90 201.60,11.90"/>
    </edge>
    <edge id=":J1_14" function="internal">
        <lane id=":J1_14_0" index="0" allow="bicycle" speed="9.68" length="6.31" width="1.50" shape="200.75,-11.90 200.11,-6.05 200.00,-5.64"/>
        <lane id=":J1_14_1" index="1" disallow="pedestrian bicycle" speed="8.89" length="6.37" width="3.20" shape="201.60,-11.90 201.08,-5.99 200.93,-5.58"/>
    </edge>
    <edge id=":J1_27" function="internal">
        <lane id=":J1_27_0" index="0" allow="bicycle" speed="5.91" length="5.29" width="1.50" shape="202.70,-9.94 202.72,-9.82 203.51,-8.34 204.84,-7.45 206.70,-7.15"/>
        <lane id=":J1_27_1" index="1" disallow="pedestrian bicycle" speed="6.78" length="4.79" width="3.20" shape="202.70,-6.98 202.88,-6.57 204.47,-5.24 206.70,-4.80"/>
    </edge>
    <edge id=":J1_28" function="internal">
        <lane id=":J1_28_0" index="0" allow="bicycle" speed="9.68" length="14.93" width="1.50" shape="200.00,-5.64 198.42,0.18 196.04,5.13 193.30,7.15"/>
        <lane id=":J1_28_1" index="1" disallow="pedestrian bicycle" speed="8.89" length="11.41" width="3.20" shape="200.93,-5.58 199.52,-1.78 196.93,0.76 193.30,1.60"/>
    </edge>
    <edge id=":J1_16" function="internal">
        <lane id=":J1_16_0" index="0" allow="bicycle" speed="5.71" length="2.70" width="1.50" shape="193.30,-7.15 195.16,-7.45 195.84,-7.90"/>
    </edge>
    <edge id=":J1_17" function="internal">
        <lane id=":J1_17_0" index="0" allow="bicycle" speed="13.89" length="13.40" width="1.50" shape="193.30,-7.15 206.70,-7.15"/>
    </edge>
    <edge id=":J1_18" function="internal">
        <lane id=":J1_18_0" index="0" disallow="pedestrian bicycle" speed="6.78" length="4.35" width="3.20" shape="193.30,-4.80 195.53,-5.24 197.12,-6.58"/>
    </edge>
    <edge id=":J1_19" function="internal">
        <lane id=":J1_19_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="13.40" width="3.20" shape="193.30,-4.80 206.70,-4.80"/>
        <lane id=":J1_19_1" index="1" disallow="pedestrian bicycle" speed="13.89" length="13.40" width="3.20" shape="193.30,-1.60 206.70,-1.60"/>
    </edge>
    <edge id=":J1_21" function="internal">
        <lane id=":J1_21_0" index="0" disallow="pedestrian bicycle" speed="8.89" length="3.20" width="3.20" shape="193.30,-1.60 196.41,-0.88"/>
    </edge>
    <edge id=":J1_29" function="internal">
        <lane id=":J1_29_0" index="0" allow="bicycle" speed="5.71" length="4.57" width="1.50" shape="195.84,-7.90 196.49,-8.34 197.28,-9.82 197.55,-11.90"/>
    </edge>
    <edge id=":J1_30" function="internal">
        <lane id=":J1_30_0" index="0" disallow="pedestrian bicycle" speed="6.78" length="5.54" width="3.20" shape="197.12,-6.58 198.08,-8.79 198.40,-11.90"/>
    </edge>
    <edge id=":J1_31" function="internal">
        <lane id=":J1_31_0" index="0" disallow="pedestrian bicycle" speed="8.89" length="14.58" width="3.20" shape="196.41,-0.88 196.93,-0.76 199.53,1.77 201.08,5.99 201.60,11.90"/>
    </edge>
    <edge id=":J1_c0" function="crossing" crossingEdges="J12J1N J1N2J1">
        <lane id=":J1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="203.20,9.90 196.80,9.90" outlineShape="203.30,11.90 196.70,11.90 196.70,10.68 196.41,9.68 195.93,8.90 195.24,8.34 194.71,8.14 196.80,7.90 203.20,7.90 205.29,8.14 204.76,8.34 204.07,8.90 203.59,9.68 203.30,10.68"/>
    </edge>
    <edge id=":J1_c1" function="crossing" crossingEdges="J12J2 J22J1">
        <lane id=":J1_c1_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="4.00" shape="204.70,-7.90 204.70,7.90" outlineShape="206.70,-8.00 206.70,7.90 205.63,8.01 204.76,8.34 204.07,8.90 203.59,9.68 203.46,10.12 202.70,7.90 202.70,-7.90 203.46,-10.12 203.59,-9.68 204.07,-8.90 204.76,-8.34 205.63,-8.01"/>
    </edge>
    <edge id=":J1_c2" function="crossing" crossingEdges="J12J1S J1S2J1">
        <lane id=":J1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="196.80,-9.90 203.20,-9.90" outlineShape="196.70,-11.90 203.30,-11.90 203.30,-10.68 203.59,-9.68 204.07,-8.90 204.76,-8.34 205.29,-8.14 203.20,-7.90 196.80,-7.90 194.71,-8.14 195.24,-8.34 195.93,-8.90 196.41,-9.68 196.70,-10.68"/>
    </edge>
    <edge id=":J1_c3" function="crossing" crossingEdges="J12J0 J02J1">
        <lane id=":J1_c3_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="4.00" shape="195.30,7.90 195.30,-7.90" outlineShape="193.30,8.00 193.30,-8.00 194.37,-8.01 195.24,-8.34 195.93,-8.90 196.41,-9.68 196.54,-10.12 197.30,-7.90 197.30,7.90 196.54,10.12 196.41,9.68 195.93,8.90 195.24,8.34 194.37,8.01"/>
    </edge>
    <edge id=":J1_w0" function="walkingarea">
        <lane id=":J1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="193.30,7.90 193.30,10.40 194.80,11.90 196.80,11.90 196.70,10.68 196.41,9.68 195.93,8.90 195.24,8.34 194.37,8.01"/>
    </edge>
    <edge id=":J1_w1" function="walkingarea">
        <lane id=":J1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="203.20,11.90 205.20,11.90 206.70,10.40 206.70,7.90 205.63,8.01 204.76,8.34 204.07,8.90 203.59,9.68 203.30,10.68"/>
    </edge>
    <edge id=":J1_w2" function="walkingarea">
        <lane id=":J1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="206.70,-7.90 206.70,-10.40 205.20,-11.90 203.20,-11.90 203.30,-10.68 203.59,-9.68 204.07,-8.90 204.76,-8.34 205.63,-8.01"/>
    </edge>
    <edge id=":J1_w3" function="walkingarea">
        <lane id=":J1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="196.80,-11.90 194.80,-11.90 193.30,-10.40 193.30,-7.90 194.37,-8.01 195.24,-8.34 195.93,-8.90 196.41,-9.68 196.70,-10.68"/>
    </edge>
    <edge id=":J1N_w0" function="walkingarea">
        <lane id=":J1N_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="196.80,100.00 194.80,100.00 205.20,100.00 203.20,100.00"/>
    </edge>
    <edge id=":J1S_w0" function="walkingarea">
        <lane id=":J1S_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="203.20,-100.00 205.20,-100.00 194.80,-100.00 196.80,-100.00"/>
    </edge>
    <edge id=":J2_0" function="internal">
        <lane id=":J2_0_0" index="0" allow="bicycle" speed="5.91" length="1.97" width="1.50" shape="397.55,11.90 397.30,9.94"/>
        <lane id=":J2_0_1" index="1" disallow="pedestrian bicycle" speed="6.78" length="5.10" width="3.20" shape="398.40,11.90 398.08,8.79 397.30,6.98"/>
    </edge>
    <edge id=":J2_2" function="internal">
        <lane id=":J2_2_0" index="0" disallow="pedestrian" speed="8.33" length="23.80" width="3.20" shape="398.40,11.90 398.40,-11.90"/>
    </edge>
    <edge id=":J2_3" function="internal">
        <lane id=":J2_3_0" index="0" allow="bicycle" speed="9.68" length="6.31" width="1.50" shape="399.25,11.90 399.89,6.05 400.00,5.64"/>
        <lane id=":J2_3_1" index="1" disallow="pedestrian bicycle" speed="8.89" length="6.37" width="3.20" shape="398.40,11.90 398.92,5.99 399.07,5.58"/>
    </edge>
    <edge id=":J2_22" function="internal">
        <lane id=":J2_22_0" index="0" allow="bicycle" speed="5.91" length="5.29" width="1.50" shape="397.30,9.94 397.28,9.82 396.49,8.34 395.16,7.45 393.30,7.15"/>
        <lane id=":J2_22_1" index="1" disallow="pedestrian bicycle" speed="6.78" length="4.79" width="3.20" shape="397.30,6.98 397.12,6.57 395.53,5.24 393.30,4.80"/>
    </edge>
    <edge id=":J2_23" function="internal">
        <lane id=":J2_23_0" index="0" allow="bicycle" speed="9.68" length="14.93" width="1.50" shape="400.00,5.64 401.58,-0.18 403.96,-5.13 406.70,-7.15"/>
        <lane id=":J2_23_1" index="1" disallow="pedestrian bicycle" speed="8.89" length="11.41" width="3.20" shape="399.07,5.58 400.47,1.77 403.07,-0.76 406.70,-1.60"/>
    </edge>
    <edge id=":J2_5" function="internal">
        <lane id=":J2_5_0" index="0" allow="bicycle" speed="5.71" length="2.70" width="1.50" shape="406.70,7.15 404.84,7.45 404.16,7.90"/>
    </edge>
    <edge id=":J2_6" function="internal">
        <lane id=":J2_6_0" index="0" allow="bicycle" speed="13.89" length="13.40" width="1.50" shape="406.70,7.15 393.30,7.15"/>
    </edge>
    <edge id=":J2_7" function="internal">
        <lane id=":J2_7_0" index="0" disallow="pedestrian bicycle" speed="6.78" length="4.35" width="3.20" shape="406.70,4.80 404.47,5.24 402.88,6.58"/>
    </edge>
    <edge id=":J2_8" function="internal">
        <lane id=":J2_8_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="13.40" width="3.20" shape="406.70,4.80 393.30,4.80"/>
        <lane id=":J2_8_1" index="1" disallow="pedestrian bicycle" speed="13.89" length="13.40" width="3.20" shape="406.70,1.60 393.30,1.60"/>
    </edge>
    <edge id=":J2_10" function="internal">
        <lane id=":J2_10_0" index="0" disallow="pedestrian bicycle" speed="8.89" length="3.20" width="3.20" shape="406.70,1.60 403.59,0.88"/>
    </edge>
    <edge id=":J2_24" function="internal">
        <lane id=":J2_24_0" index="0" allow="bicycle" speed="5.71" length="4.57" width="1.50" shape="404.16,7.90 403.51,8.34 402.72,9.82 402.45,11.90"/>
    </edge>
    <edge id=":J2_25" function="internal">
        <lane id=":J2_25_0" index="0" disallow="pedestrian bicycle" speed="6.78" length="5.54" width="3.20" shape="402.88,6.58 401.92,8.79 401.60,11.90"/>
    </edge>
    <edge id=":J2_26" function="internal">
        <lane id=":J2_26_0" index="0" disallow="pedestrian bicycle" speed="8.89" length="14.58" width="3.20" shape="403.59,0.88 403.07,0.76 400.48,-1.77 398.92,-5.99 398.40,-11.90"/>
    </edge>
    <edge id=":J2_11" function="internal">
        <lane id=":J2_11_0" index="0" allow="bicycle" speed="5.91" length="1.97" width="1.50" shape="402.45,-11.90 402.70,-9.94"/>
        <lane id=":J2_11_1" index="1" disallow="pedestrian bicycle" speed="6.78" length="5.10" width="3.20" shape="401.60,-11.90 401.92,-8.79 402.70,-6.98"/>
    </edge>
    <edge id=":J2_13" function="internal">
        <lane id=":J2_13_0" index="0" disallow="pedestrian" speed="8.33" length="23.80" width="3.20" shape="401.60,-11.90 401.60,11.90"/>
    </edge>
    <edge id=":J2_14" function="internal">
        <lane id=":J2_14_0" index="0" allow="bicycle" speed="9.68" length="6.31" width="1.50" shape="400.75,-11.90 400.11,-6.05 400.00,-5.64"/>
        <lane id=":J2_14_1" index="1" disallow="pedestrian bicycle" speed="8.89" length="6.37" width="3.20" shape="401.60,-11.90 401.08,-5.99 400.93,-5.58"/>
    </edge>
    <edge id=":J2_27" function="internal">
        <lane id=":J2_27_0" index="0" allow="bicycle" speed="5.91" length="5.29" width="1.50" shape="402.70,-9.94 402.72,-9.82 403.51,-8.34 404.84,-7.45 406.70,-7.15"/>
        <lane id=":J2_27_1" index="1" disallow="pedestrian bicycle" speed="6.78" length="4.79" width="3.20" shape="402.70,-6.98 402.88,-6.57 404.47,-5.24 406.70,-4.80"/>
    </edge>
    <edge id=":J2_28" function="internal">
        <lane id=":J2_28_0" index="0" allow="bicycle" speed="9.68" length="14.93" width="1.50" shape="400.00,-5.64 398.42,0.18 396.04,5.13 393.30,7.15"/>
        <lane id=":J2_28_1" index="1" disallow="pedestrian bicycle" speed="8.89" length="11.41" width="3.20" shape="400.93,-5.58 399.53,-1.78 396.93,0.76 393.30,1.60"/>
    </edge>
    <edge id=":J2_16" function="internal">
        <lane id=":J2_16_0" index="0" allow="bicycle" speed="5.71" length="2.70" width="1.50" shape="393.30,-7.15 395.16,-7.45 395.84,-7.90"/>
    </edge>
    <edge id=":J2_17" function="internal">
        <lane id=":J2_17_0" index="0" allow="bicycle" speed="13.89" length="13.40" width="1.50" shape="393.30,-7.15 406.70,-7.15"/>
    </edge>
    <edge id=":J2_18" function="internal">
        <lane id=":J2_18_0" index="0" disallow="pedestrian bicycle" speed="6.78" length="4.35" width="3.20" shape="393.30,-4.80 395.53,-5.24 397.12,-6.58"/>
    </edge>
    <edge id=":J2_19" function="internal">
        <lane id=":J2_19_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="13.40" width="3.20" shape="393.30,-4.80 406.70,-4.80"/>
        <lane id=":J2_19_1" index="1" disallow="pedestrian bicycle" speed="13.89" length="13.40" width="3.20" shape="393.30,-1.60 406.70,-1.60"/>
    </edge>
    <edge id=":J2_21" function="internal">
        <lane id=":J2_21_0" index="0" disallow="pedestrian bicycle" speed="8.89" length="3.20" width="3.20" shape="393.30,-1.60 396.41,-0.88"/>
    </edge>
    <edge id=":J2_29" function="internal">
        <lane id=":J2_29_0" index="0" allow="bicycle" speed="5.71" length="4.57" width="1.50" shape="395.84,-7.90 396.49,-8.34 397.28,-9.82 397.55,-11.90"/>
    </edge>
    <edge id=":J2_30" function="internal">
        <lane id=":J2_30_0" index="0" disallow="pedestrian bicycle" speed="6.78" length="5.54" width="3.20" shape="397.12,-6.58 398.08,-8.79 398.40,-11.90"/>
    </edge>
    <edge id=":J2_31" function="internal">
        <lane id=":J2_31_0" index="0" disallow="pedestrian bicycle" speed="8.89" length="14.58" width="3.20" shape="396.41,-0.88 396.93,-0.76 399.52,1.77 401.08,5.99 401.60,11.90"/>
    </edge>
    <edge id=":J2_c0" function="crossing" crossingEdges="J22J2N J2N2J2">
        <lane id=":J2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="403.20,9.90 396.80,9.90" outlineShape="403.20,11.90 396.80,11.90 396.70,10.68 396.41,9.68 395.92,8.90 395.24,8.34 394.71,8.14 396.80,7.90 403.20,7.90 405.29,8.14 404.76,8.34 404.08,8.90 403.59,9.68 403.30,10.68"/>
    </edge>
    <edge id=":J2_c1" function="crossing" crossingEdges="J22E E2J2">
        <lane id=":J2_c1_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="4.00" shape="404.70,-7.90 404.70,7.90" outlineShape="406.70,-8.00 406.70,7.90 405.63,8.01 404.76,8.34 404.08,8.90 403.59,9.68 403.46,10.12 402.70,7.90 402.70,-7.90 403.46,-10.12 403.59,-9.68 404.08,-8.90 404.76,-8.34 405.63,-8.01"/>
    </edge>
    <edge id=":J2_c2" function="crossing" crossingEdges="J22J2S J2S2J2">
        <lane id=":J2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="396.80,-9.90 403.20,-9.90" outlineShape="396.80,-11.90 403.20,-11.90 403.30,-10.68 403.59,-9.68 404.08,-8.90 404.76,-8.34 405.29,-8.14 403.20,-7.90 396.80,-7.90 394.71,-8.14 395.24,-8.34 395.92,-8.90 396.41,-9.68 396.70,-10.68"/>
    </edge>
    <edge id=":J2_c3" function="crossing" crossingEdges="J22J1 J12J2">
        <lane id=":J2_c3_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="4.00" shape="395.30,7.90 395.30,-7.90" outlineShape="393.30,8.00 393.30,-8.00 394.37,-8.01 395.24,-8.34 395.92,-8.90 396.41,-9.68 396.54,-10.12 397.30,-7.90 397.30,7.90 396.54,10.12 396.41,9.68 395.92,8.90 395.24,8.34 394.37,8.01"/>
    </edge>
    <edge id=":J2_w0" function="walkingarea">
        <lane id=":J2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="393.30,7.90 393.30,10.40 394.80,11.90 396.80,11.90 396.70,10.68 396.41,9.68 395.92,8.90 395.24,8.34 394.37,8.01"/>
    </edge>
    <edge id=":J2_w1" function="walkingarea">
        <lane id=":J2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="403.20,11.90 405.20,11.90 406.70,10.40 406.70,7.90 405.63,8.01 404.76,8.34 404.08,8.90 403.59,9.68 403.30,10.68"/>
    </edge>
    <edge id=":J2_w2" function="walkingarea">
        <lane id=":J2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="406.70,-7.90 406.70,-10.40 405.20,-11.90 403.20,-11.90 403.30,-10.68 403.59,-9.68 404.08,-8.90 404.76,-8.34 405.63,-8.01"/>
    </edge>
    <edge id=":J2_w3" function="walkingarea">
        <lane id=":J2_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="396.80,-11.90 394.80,-11.90 393.30,-10.40 393.30,-7.90 394.37,-8.01 395.24,-8.34 395.92,-8.90 396.41,-9.68 396.70,-10.68"/>
    </edge>
    <edge id=":J2N_w0" function="walkingarea">
        <lane id=":J2N_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="396.80,100.00 394.80,100.00 405.20,100.00 403.20,100.00"/>
    </edge>
    <edge id=":J2S_w0" function="walkingarea">
        <lane id=":J2S_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="403.20,-100.00 405.20,-100.00 394.80,-100.00 396.80,-100.00"/>
    </edge>
    <edge id=":W_w0" function="walkingarea">
        <lane id=":W_w0_0" index="0" allow="pedestrian" speed="2.78" length="18.30" width="2.50" shape="-150.00,-7.90 -150.00,-10.40 -150.00,10.40 -150.00,7.90"/>
    </edge>

    <edge id="E2J2" from="E" to="J2" priority="3" type="main">
        <lane id="E2J2_0" index="0" allow="pedestrian" speed="13.89" length="143.30" width="2.50" shape="550.00,9.15 406.70,9.15"/>
        <lane id="E2J2_1" index="1" allow="bicycle" speed="13.89" length="143.30" width="1.50" shape="550.00,7.15 406.70,7.15"/>
        <lane id="E2J2_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="143.30" width="3.20" shape="550.00,4.80 406.70,4.80"/>
        <lane id="E2J2_3" index="3" disallow="pedestrian bicycle" speed="13.89" length="143.30" width="3.20" shape="550.00,1.60 406.70,1.60"/>
    </edge>
    <edge id="J02J0N" from="J0" to="J0N" priority="1" type="side">
        <lane id="J02J0N_0" index="0" allow="pedestrian" speed="8.33" length="88.10" width="2.00" shape="4.20,11.90 4.20,100.00"/>
        <lane id="J02J0N_1" index="1" disallow="pedestrian" speed="8.33" length="88.10" width="3.20" shape="1.60,11.90 1.60,100.00"/>
    </edge>
    <edge id="J02J0S" from="J0" to="J0S" priority="1" type="side">
        <lane id="J02J0S_0" index="0" allow="pedestrian" speed="8.33" length="88.10" width="2.00" shape="-4.20,-11.90 -4.20,-100.00"/>
        <lane id="J02J0S_1" index="1" disallow="pedestrian" speed="8.33" length="88.10" width="3.20" shape="-1.60,-11.90 -1.60,-100.00"/>
    </edge>
    <edge id="J02J1" from="J0" to="J1" priority="3" type="main">
        <lane id="J02J1_0" index="0" allow="pedestrian" speed="13.89" length="186.60" width="2.50" shape="6.70,-9.15 193.30,-9.15"/>
        <lane id="J02J1_1" index="1" allow="bicycle" speed="13.89" length="186.60" width="1.50" shape="6.70,-7.15 193.30,-7.15"/>
        <lane id="J02J1_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="186.60" width="3.20" shape="6.70,-4.80 193.30,-4.80"/>
        <lane id="J02J1_3" index="3" disallow="pedestrian bicycle" speed="13.89" length="186.60" width="3.20" shape="6.70,-1.60 193.30,-1.60"/>
    </edge>
    <edge id="J02W" from="J0" to="W" priority="3" type="main">
        <lane id="J02W_0" index="0" allow="pedestrian" speed="13.89" length="143.30" width="2.50" shape="-6.70,9.15 -150.00,9.15"/>
        <lane id="J02W_1" index="1" allow="bicycle" speed="13.89" length="143.30" width="1.50" shape="-6.70,7.15 -150.00,7.15"/>
        <lane id="J02W_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="143.30" width="3.20" shape="-6.70,4.80 -150.00,4.80"/>
        <lane id="J02W_3" index="3" disallow="pedestrian bicycle" speed="13.89" length="143.30" width="3.20" shape="-6.70,1.60 -150.00,1.60"/>
    </edge>
    <edge id="J0N2J0" from="J0N" to="J0" priority="1" type="side">
        <lane id="J0N2J0_0" index="0" allow="pedestrian" speed="8.33" length="88.10" width="2.00" shape="-4.20,100.00 -4.20,11.90"/>
        <lane id="J0N2J0_1" index="1" disallow="pedestrian" speed="8.33" length="88.10" width="3.20" shape="-1.60,100.00 -1.60,11.90"/>
    </edge>
    <edge id="J0S2J0" from="J0S" to="J0" priority="1" type="side">
        <lane id="J0S2J0_0" index="0" allow="pedestrian" speed="8.33" length="88.10" width="2.00" shape="4.20,-100.00 4.20,-11.90"/>
        <lane id="J0S2J0_1" index="1" disallow="pedestrian" speed="8.33" length="88.10" width="3.20" shape="1.60,-100.00 1.60,-11.90"/>
    </edge>
    <edge id="J12J0" from="J1" to="J0" priority="3" type="main">
        <lane id="J12J0_0" index="0" allow="pedestrian" speed="13.89" length="186.60" width="2.50" shape="193.30,9.15 6.70,9.15"/>
        <lane id="J12J0_1" index="1" allow="bicycle" speed="13.89" length="186.60" width="1.50" shape="193.30,7.15 6.70,7.15"/>
        <lane id="J12J0_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="186.60" width="3.20" shape="193.30,4.80 6.70,4.80"/>
        <lane id="J12J0_3" index="3" disallow="pedestrian bicycle" speed="13.89" length="186.60" width="3.20" shape="193.30,1.60 6.70,1.60"/>
    </edge>
    <edge id="J12J1N" from="J1" to="J1N" priority="1" type="side">
        <lane id="J12J1N_0" index="0" allow="pedestrian" speed="8.33" length="88.10" width="2.00" shape="204.20,11.90 204.20,100.00"/>
        <lane id="J12J1N_1" index="1" disallow="pedestrian" speed="8.33" length="88.10" width="3.20" shape="201.60,11.90 201.60,100.00"/>
    </edge>
    <edge id="J12J1S" from="J1" to="J1S" priority="1" type="side">
        <lane id="J12J1S_0" index="0" allow="pedestrian" speed="8.33" length="88.10" width="2.00" shape="195.80,-11.90 195.80,-100.00"/>
        <lane id="J12J1S_1" index="1" disallow="pedestrian" speed="8.33" length="88.10" width="3.20" shape="198.40,-11.90 198.40,-100.00"/>
    </edge>
    <edge id="J12J2" from="J1" to="J2" priority="3" type="main">
        <lane id="J12J2_0" index="0" allow="pedestrian" speed="13.89" length="186.60" width="2.50" shape="206.70,-9.15 393.30,-9.15"/>
        <lane id="J12J2_1" index="1" allow="bicycle" speed="13.89" length="186.60" width="1.50" shape="206.70,-7.15 393.30,-7.15"/>
        <lane id="J12J2_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="186.60" width="3.20" shape="206.70,-4.80 393.30,-4.80"/>
        <lane id="J12J2_3" index="3" disallow="pedestrian bicycle" speed="13.89" length="186.60" width="3.20" shape="206.70,-1.60 393.30,-1.60"/>
    </edge>
    <edge id="J1N2J1" from="J1N" to="J1" priority="1" type="side">
        <lane id="J1N2J1_0" index="0" allow="pedestrian" speed="8.33" length="88.10" width="2.00" shape="195.80,100.00 195.80,11.90"/>
        <lane id="J1N2J1_1" index="1" disallow="pedestrian" speed="8.33" length="88.10" width="3.20" shape="198.40,100.00 198.40,11.90"/>
    </edge>
    <edge id="J1S2J1" from="J1S" to="J1" priority="1" type="side">
        <lane id="J1S2J1_0" index="0" allow="pedestrian" speed="8.33" length="88.10" width="2.00" shape="204.20,-100.00 204.20,-11.90"/>
        <lane id="J1S2J1_1" index="1" disallow="pedestrian" speed="8.33" length="88.10" width="3.20" shape="201.60,-100.00 201.60,-11.90"/>
    </edge>
    <edge id="J22E" from="J2" to="E" priority="3" type="main">
        <lane id="J22E_0" index="0" allow="pedestrian" speed="13.89" length="143.30" width="2.50" shape="406.70,-9.15 550.00,-9.15"/>
        <lane id="J22E_1" index="1" allow="bicycle" speed="13.89" length="143.30" width="1.50" shape="406.70,-7.15 550.00,-7.15"/>
        <lane id="J22E_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="143.30" width="3.20" shape="406.70,-4.80 550.00,-4.80"/>
        <lane id="J22E_3" index="3" disallow="pedestrian bicycle" speed="13.89" length="143.30" width="3.20" shape="406.70,-1.60 550.00,-1.60"/>
    </edge>
    <edge id="J22J1" from="J2" to="J1" priority="3" type="main">
        <lane id="J22J1_0" index="0" allow="pedestrian" speed="13.89" length="186.60" width="2.50" shape="393.30,9.15 206.70,9.15"/>
        <lane id="J22J1_1" index="1" allow="bicycle" speed="13.89" length="186.60" width="1.50" shape="393.30,7.15 206.70,7.15"/>
        <lane id="J22J1_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="186.60" width="3.20" shape="393.30,4.80 206.70,4.80"/>
        <lane id="J22J1_3" index="3" disallow="pedestrian bicycle" speed="13.89" length="186.60" width="3.20" shape="393.30,1.60 206.70,1.60"/>
    </edge>
    <edge id="J22J2N" from="J2" to="J2N" priority="1" type="side">
        <lane id="J22J2N_0" index="0" allow="pedestrian" speed="8.33" length="88.10" width="2.00" shape="404.20,11.90 404.20,100.00"/>
        <lane id="J22J2N_1" index="1" disallow="pedestrian" speed="8.33" length="88.10" width="3.20" shape="401.60,11.90 401.60,100.00"/>
    </edge>
    <edge id="J22J2S" from="J2" to="J2S" priority="1" type="side">
        <lane id="J22J2S_0" index="0" allow="pedestrian" speed="8.33" length="88.10" width="2.00" shape="395.80,-11.90 395.80,-100.00"/>
        <lane id="J22J2S_1" index="1" disallow="pedestrian" speed="8.33" length="88.10" width="3.20" shape="398.40,-11.90 398.40,-100.00"/>
    </edge>
    <edge id="J2N2J2" from="J2N" to="J2" priority="1" type="side">
        <lane id="J2N2J2_0" index="0" allow="pedestrian" speed="8.33" length="88.10" width="2.00" shape="395.80,100.00 395.80,11.90"/>
        <lane id="J2N2J2_1" index="1" disallow="pedestrian" speed="8.33" length="88.10" width="3.20" shape="398.40,100.00 398.40,11.90"/>
    </edge>
    <edge id="J2S2J2" from="J2S" to="J2" priority="1" type="side">
        <lane id="J2S2J2_0" index="0" allow="pedestrian" speed="8.33" length="88.10" width="2.00" shape="404.20,-100.00 404.20,-11.90"/>
        <lane id="J2S2J2_1" index="1" disallow="pedestrian" speed="8.33" length="88.10" width="3.20" shape="401.60,-100.00 401.60,-11.90"/>
    </edge>
    <edge id="W2J0" from="W" to="J0" priority="3" type="main">
        <lane id="W2J0_0" index="0" allow="pedestrian" speed="13.89" length="143.30" width="2.50" shape="-150.00,-9.15 -6.70,-9.15"/>
        <lane id="W2J0_1" index="1" allow="bicycle" speed="13.89" length="143.30" width="1.50" shape="-150.00,-7.15 -6.70,-7.15"/>
        <lane id="W2J0_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="143.30" width="3.20" shape="-150.00,-4.80 -6.70,-4.80"/>
        <lane id="W2J0_3" index="3" disallow="pedestrian bicycle" speed="13.89" length="143.30" width="3.20" shape="-150.00,-1.60 -6.70,-1.60"/>
    </edge>

    <tlLogic id="J0" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrrrgGgGGgrrrrrgGgGGgGrGr"/>
        <phase duration="5"  state="rrrrrgGgGGgrrrrrgGgGGgrrrr"/>
        <phase duration="3"  state="rrrrryyyyyyrrrrryyyyyyrrrr"/>
        <phase duration="37" state="ggGggrrrrrrggGggrrrrrrrGrG"/>
        <phase duration="5"  state="ggGggrrrrrrggGggrrrrrrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrrryyyyyrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J1" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrrrgGgGGgrrrrrgGgGGgGrGr"/>
        <phase duration="5"  state="rrrrrgGgGGgrrrrrgGgGGgrrrr"/>
        <phase duration="3"  state="rrrrryyyyyyrrrrryyyyyyrrrr"/>
        <phase duration="37" state="ggGggrrrrrrggGggrrrrrrrGrG"/>
        <phase duration="5"  state="ggGggrrrrrrggGggrrrrrrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrrryyyyyrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J2" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrrrgGgGGgrrrrrgGgGGgGrGr"/>
        <phase duration="5"  state="rrrrrgGgGGgrrrrrgGgGGgrrrr"/>
        <phase duration="3"  state="rrrrryyyyyyrrrrryyyyyyrrrr"/>
        <phase duration="37" state="ggGggrrrrrrggGggrrrrrrrGrG"/>
        <phase duration="5"  state="ggGggrrrrrrggGggrrrrrrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrrryyyyyrrrrrrrrrr"/>
    </tlLogic>

    <junction id="E" type="dead_end" x="550.00" y="0.00" incLanes="J22E_0 J22E_1 J22E_2 J22E_3" intLanes="" shape="550.00,0.00 550.00,-10.40 550.00,0.00"/>
    <junction id="J0" type="traffic_light" x="0.00" y="0.00" incLanes="J0N2J0_0 J0N2J0_1 J12J0_0 J12J0_1 J12J0_2 J12J0_3 J0S2J0_0 J0S2J0_1 W2J0_0 W2J0_1 W2J0_2 W2J0_3 :J0_w1_0 :J0_w2_0 :J0_w3_0 :J0_w0_0" intLanes=":J0_22_0 :J0_22_1 :J0_2_0 :J0_23_0 :J0_23_1 :J0_24_0 :J0_6_0 :J0_25_0 :J0_8_0 :J0_8_1 :J0_26_0 :J0_27_0 :J0_27_1 :J0_13_0 :J0_28_0 :J0_28_1 :J0_29_0 :J0_17_0 :J0_30_0 :J0_19_0 :J0_19_1 :J0_31_0 :J0_c0_0 :J0_c1_0 :J0_c2_0 :J0_c3_0" shape="-5.20,11.90 5.20,11.90 5.37,11.07 5.58,10.78 5.87,10.57 6.24,10.44 6.70,10.40 6.70,-10.40 5.87,-10.57 5.58,-10.78 5.37,-11.07 5.24,-11.44 5.20,-11.90 -5.20,-11.90 -5.37,-11.07 -5.58,-10.78 -5.87,-10.57 -6.24,-10.44 -6.70,-10.40 -6.70,10.40 -5.87,10.57 -5.58,10.78 -5.37,11.07 -5.24,11.44">
        <request index="0"  response="10010000000000000001000000" foes="10010000000100000001000000" cont="1"/>
        <request index="1"  response="10010000000000001101000000" foes="10010000001100001101000000" cont="1"/>
        <request index="2"  response="01011111110000011101000000" foes="01011111111100011101000000" cont="0"/>
        <request index="3"  response="00111110100011111101000000" foes="00111110100011111101000000" cont="1"/>
        <request index="4"  response="00111110000011011101000000" foes="00111110000011011101000000" cont="1"/>
        <request index="5"  response="00110000000000000000000000" foes="00111000000010000010000000" cont="1"/>
        <request index="6"  response="10100000000100000000011011" foes="10101000000110000010011111" cont="0"/>
        <request index="7"  response="00110000000000000001100000" foes="00111000000010000001100000" cont="1"/>
        <request index="8"  response="10100000000100000000011010" foes="10101000001110000000011110" cont="0"/>
        <request index="9"  response="10100000001100000000011000" foes="10101000001110000000011110" cont="0"/>
        <request index="10" response="01100111111100000000011000" foes="01100111111110000000011100" cont="1"/>
        <request index="11" response="01100000100000000000000000" foes="01100000100000000000001000" cont="1"/>
        <request index="12" response="01100110100000000000000000" foes="01100110100000000000011000" cont="1"/>
        <request index="13" response="01011110100000011111100000" foes="01011110100000011111111000" cont="0"/>
        <request index="14" response="11001110100000011101000111" foes="11001110100000011101000111" cont="1"/>
        <request index="15" response="11001110100000011100000110" foes="11001110100000011100000110" cont="1"/>
        <request index="16" response="11000000000000000000000000" foes="11000001000000010000000100" cont="1"/>
        <request index="17" response="10100000001101100000001000" foes="10100001001111110000001100" cont="0"/>
        <request index="18" response="11000000110000000000000000" foes="11000000110000010000000100" cont="1"/>
        <request index="19" response="10100000001101000000001000" foes="10100000001111010000011100" cont="0"/>
        <request index="20" response="10100000001100000000011000" foes="10100000001111010000011100" cont="0"/>
        <request index="21" response="10010000001100001111111000" foes="10010000001110001111111100" cont="1"/>
        <request index="22" response="00000000000000000000000000" foes="00001000000010000010111111" cont="0"/>
        <request index="23" response="00000000000000000000000000" foes="00000110100001111111111000" cont="0"/>
        <request index="24" response="00000000000000000000000000" foes="00000001011111110000000100" cont="0"/>
        <request index="25" response="00000000000000000000000000" foes="00001111111100001101000011" cont="0"/>
    </junction>
    <junction id="J0N" type="dead_end" x="0.00" y="100.00" incLanes="J02J0N_0 J02J0N_1" intLanes="" shape="0.00,100.00 5.20,100.00 0.00,100.00"/>
    <junction id="J0S" type="dead_end" x="0.00" y="-100.00" incLanes="J02J0S_0 J02J0S_1" intLanes="" shape="0.00,-100.00 -5.20,-100.00 0.00,-100.00"/>
    <junction id="J1" type="traffic_light" x="200.00" y="0.00" incLanes="J1N2J1_0 J1N2J1_1 J22J1_0 J22J1_1 J22J1_2 J22J1_3 J1S2J1_0 J1S2J1_1 J02J1_0 J02J1_1 J02J1_2 J02J1_3 :J1_w1_0 :J1_w2_0 :J1_w3_0 :J1_w0_0" intLanes=":J1_22_0 :J1_22_1 :J1_2_0 :J1_23_0 :J1_23_1 :J1_24_0 :J1_6_0 :J1_25_0 :J1_8_0 :J1_8_1 :J1_26_0 :J1_27_0 :J1_27_1 :J1_13_0 :J1_28_0 :J1_28_1 :J1_29_0 :J1_17_0 :J1_30_0 :J1_19_0 :J1_19_1 :J1_31_0 :J1_c0_0 :J1_c1_0 :J1_c2_0 :J1_c3_0" shape="194.80,11.90 205.20,11.90 205.37,11.07 205.57,10.78 205.87,10.57 206.24,10.44 206.70,10.40 206.70,-10.40 205.87,-10.57 205.57,-10.78 205.37,-11.07 205.24,-11.44 205.20,-11.90 194.80,-11.90 194.63,-11.07 194.43,-10.78 194.13,-10.57 193.76,-10.44 193.30,-10.40 193.30,10.40 194.13,10.57 194.43,10.78 194.63,11.07 194.76,11.44">
        <request index="0"  response="10010000000000000001000000" foes="10010000000100000001000000" cont="1"/>
        <request index="1"  response="10010000000000001101000000" foes="10010000001100001101000000" cont="1"/>
        <request index="2"  response="01011111110000011101000000" foes="01011111111100011101000000" cont="0"/>
        <request index="3"  response="00111110100011111101000000" foes="00111110100011111101000000" cont="1"/>
        <request index="4"  response="00111110000011011101000000" foes="00111110000011011101000000" cont="1"/>
        <request index="5"  response="00110000000000000000000000" foes="00111000000010000010000000" cont="1"/>
        <request index="6"  response="10100000000100000000011011" foes="10101000000110000010011111" cont="0"/>
        <request index="7"  response="00110000000000000001100000" foes="00111000000010000001100000" cont="1"/>
        <request index="8"  response="10100000000100000000011010" foes="10101000001110000000011110" cont="0"/>
        <request index="9"  response="10100000001100000000011000" foes="10101000001110000000011110" cont="0"/>
        <request index="10" response="01100111111100000000011000" foes="01100111111110000000011100" cont="1"/>
        <request index="11" response="01100000100000000000000000" foes="01100000100000000000001000" cont="1"/>
        <request index="12" response="01100110100000000000000000" foes="01100110100000000000011000" cont="1"/>
        <request index="13" response="01011110100000011111100000" foes="01011110100000011111111000" cont="0"/>
        <request index="14" response="11001110100000011101000111" foes="11001110100000011101000111" cont="1"/>
        <request index="15" response="11001110100000011100000110" foes="11001110100000011100000110" cont="1"/>
        <request index="16" response="11000000000000000000000000" foes="11000001000000010000000100" cont="1"/>
        <request index="17" response="10100000001101100000001000" foes="10100001001111110000001100" cont="0"/>
        <request index="18" response="11000000110000000000000000" foes="11000000110000010000000100" cont="1"/>
        <request index="19" response="10100000001101000000001000" foes="10100000001111010000011100" cont="0"/>
        <request index="20" response="10100000001100000000011000" foes="10100000001111010000011100" cont="0"/>
        <request index="21" response="10010000001100001111111000" foes="10010000001110001111111100" cont="1"/>
        <request index="22" response="00000000000000000000000000" foes="00001000000010000010111111" cont="0"/>
        <request index="23" response="00000000000000000000000000" foes="00000110100001111111111000" cont="0"/>
        <request index="24" response="00000000000000000000000000" foes="00000001011111110000000100" cont="0"/>
        <request index="25" response="00000000000000000000000000" foes="00001111111100001101000011" cont="0"/>
    </junction>
    <junction id="J1N" type="dead_end" x="200.00" y="100.00" incLanes="J12J1N_0 J12J1N_1" intLanes="" shape="200.00,100.00 205.20,100.00 200.00,100.00"/>
    <junction id="J1S" type="dead_end" x="200.00" y="-100.00" incLanes="J12J1S_0 J12J1S_1" intLanes="" shape="200.00,-100.00 194.80,-100.00 200.00,-100.00"/>
    <junction id="J2" type="traffic_light" x="400.00" y="0.00" incLanes="J2N2J2_0 J2N2J2_1 E2J2_0 E2J2_1 E2J2_2 E2J2_3 J2S2J2_0 J2S2J2_1 J12J2_0 J12J2_1 J12J2_2 J12J2_3 :J2_w1_0 :J2_w2_0 :J2_w3_0 :J2_w0_0" intLanes=":J2_22_0 :J2_22_1 :J2_2_0 :J2_23_0 :J2_23_1 :J2_24_0 :J2_6_0 :J2_25_0 :J2_8_0 :J2_8_1 :J2_26_0 :J2_27_0 :J2_27_1 :J2_13_0 :J2_28_0 :J2_28_1 :J2_29_0 :J2_17_0 :J2_30_0 :J2_19_0 :J2_19_1 :J2_31_0 :J2_c0_0 :J2_c1_0 :J2_c2_0 :J2_c3_0" shape="394.80,11.90 405.20,11.90 405.37,11.07 405.57,10.78 405.87,10.57 406.24,10.44 406.70,10.40 406.70,-10.40 405.87,-10.57 405.57,-10.78 405.37,-11.07 405.24,-11.44 405.20,-11.90 394.80,-11.90 394.63,-11.07 394.43,-10.78 394.13,-10.57 393.76,-10.44 393.30,-10.40 393.30,10.40 394.13,10.57 394.43,10.78 394.63,11.07 394.76,11.44">
        <request index="0"  response="10010000000000000001000000" foes="10010000000100000001000000" cont="1"/>
        <request index="1"  response="10010000000000001101000000" foes="10010000001100001101000000" cont="1"/>
        <request index="2"  response="01011111110000011101000000" foes="01011111111100011101000000" cont="0"/>
        <request index="3"  response="00111110100011111101000000" foes="00111110100011111101000000" cont="1"/>
        <request index="4"  response="00111110000011011101000000" foes="00111110000011011101000000" cont="1"/>
        <request index="5"  response="00110000000000000000000000" foes="00111000000010000010000000" cont="1"/>
        <request index="6"  response="10100000000100000000011011" foes="10101000000110000010011111" cont="0"/>
        <request index="7"  response="00110000000000000001100000" foes="00111000000010000001100000" cont="1"/>
        <request index="8"  response="10100000000100000000011010" foes="10101000001110000000011110" cont="0"/>
        <request index="9"  response="10100000001100000000011000" foes="10101000001110000000011110" cont="0"/>
        <request index="10" response="01100111111100000000011000" foes="01100111111110000000011100" cont="1"/>
        <request index="11" response="01100000100000000000000000" foes="01100000100000000000001000" cont="1"/>
        <request index="12" response="01100110100000000000000000" foes="01100110100000000000011000" cont="1"/>
        <request index="13" response="01011110100000011111100000" foes="01011110100000011111111000" cont="0"/>
        <request index="14" response="11001110100000011101000111" foes="11001110100000011101000111" cont="1"/>
        <request index="15" response="11001110100000011100000110" foes="11001110100000011100000110" cont="1"/>
        <request index="16" response="11000000000000000000000000" foes="11000001000000010000000100" cont="1"/>
        <request index="17" response="10100000001101100000001000" foes="10100001001111110000001100" cont="0"/>
        <request index="18" response="11000000110000000000000000" foes="11000000110000010000000100" cont="1"/>
        <request index="19" response="10100000001101000000001000" foes="10100000001111010000011100" cont="0"/>
        <request index="20" response="10100000001100000000011000" foes="10100000001111010000011100" cont="0"/>
        <request index="21" response="10010000001100001111111000" foes="10010000001110001111111100" cont="1"/>
        <request index="22" response="00000000000000000000000000" foes="00001000000010000010111111" cont="0"/>
        <request index="23" response="00000000000000000000000000" foes="00000110100001111111111000" cont="0"/>
        <request index="24" response="00000000000000000000000000" foes="00000001011111110000000100" cont="0"/>
        <request index="25" response="00000000000000000000000000" foes="00001111111100001101000011" cont="0"/>
    </junction>
    <junction id="J2N" type="dead_end" x="400.00" y="100.00" incLanes="J22J2N_0 J22J2N_1" intLanes="" shape="400.00,100.00 405.20,100.00 400.00,100.00"/>
    <junction id="J2S" type="dead_end" x="400.00" y="-100.00" incLanes="J22J2S_0 J22J2S_1" intLanes="" shape="400.00,-100.00 394.80,-100.00 400.00,-100.00"/>
    <junction id="W" type="dead_end" x="-150.00" y="0.00" incLanes="J02W_0 J02W_1 J02W_2 J02W_3" intLanes="" shape="-150.00,0.00 -150.00,10.40 -150.00,0.00"/>

    <junction id=":J0_22_0" type="internal" x="-2.70" y="9.94" incLanes=":J0_0_0" intLanes=":J0_6_0 :J0_8_0 :J0_8_1 :J0_14_0 :J0_14_1 :J0_c0_0 :J0_c3_0"/>
    <junction id=":J0_22_1" type="internal" x="-2.70" y="6.98" incLanes=":J0_0_1" intLanes=":J0_6_0 :J0_8_0 :J0_8_1 :J0_14_0 :J0_14_1 :J0_c0_0 :J0_c3_0"/>
    <junction id=":J0_23_0" type="internal" x="-0.00" y="5.64" incLanes=":J0_3_0 J0S2J0_1" intLanes=":J0_6_0 :J0_8_0 :J0_8_1 :J0_10_0 :J0_11_0 :J0_11_1 :J0_13_0 :J0_14_0 :J0_17_0 :J0_19_0 :J0_19_1 :J0_21_0 :J0_c0_0 :J0_c1_0"/>
    <junction id=":J0_23_1" type="internal" x="-0.93" y="5.58" incLanes=":J0_3_1 J0S2J0_1" intLanes=":J0_6_0 :J0_8_0 :J0_8_1 :J0_10_0 :J0_11_0 :J0_11_1 :J0_13_0 :J0_14_0 :J0_17_0 :J0_19_0 :J0_19_1 :J0_21_0 :J0_c0_0 :J0_c1_0"/>
    <junction id=":J0_24_0" type="internal" x="4.16" y="7.90" incLanes=":J0_5_0" intLanes=":J0_7_0 :J0_13_0 :J0_21_0 :J0_c0_0 :J0_c1_0"/>
    <junction id=":J0_25_0" type="internal" x="2.88" y="6.58" incLanes=":J0_7_0 J12J0_1" intLanes=":J0_5_0 :J0_6_0 :J0_13_0 :J0_21_0 :J0_c0_0 :J0_c1_0"/>
    <junction id=":J0_26_0" type="internal" x="3.59" y="0.88" incLanes=":J0_10_0 W2J0_1 W2J0_2 W2J0_3" intLanes=":J0_2_0 :J0_3_0 :J0_3_1 :J0_13_0 :J0_14_0 :J0_14_1 :J0_16_0 :J0_17_0 :J0_18_0 :J0_19_0 :J0_19_1 :J0_c1_0 :J0_c2_0"/>
    <junction id=":J0_27_0" type="internal" x="2.70" y="-9.94" incLanes=":J0_11_0" intLanes=":J0_3_0 :J0_3_1 :J0_17_0 :J0_19_0 :J0_19_1 :J0_c1_0 :J0_c2_0"/>
    <junction id=":J0_27_1" type="internal" x="2.70" y="-6.98" incLanes=":J0_11_1" intLanes=":J0_3_0 :J0_3_1 :J0_17_0 :J0_19_0 :J0_19_1 :J0_c1_0 :J0_c2_0"/>
    <junction id=":J0_28_0" type="internal" x="0.00" y="-5.64" incLanes=":J0_14_0 J0N2J0_1" intLanes=":J0_0_0 :J0_0_1 :J0_2_0 :J0_3_0 :J0_6_0 :J0_8_0 :J0_8_1 :J0_10_0 :J0_17_0 :J0_19_0 :J0_19_1 :J0_21_0 :J0_c2_0 :J0_c3_0"/>
    <junction id=":J0_28_1" type="internal" x="0.93" y="-5.58" incLanes=":J0_14_1 J0N2J0_1" intLanes=":J0_0_0 :J0_0_1 :J0_2_0 :J0_3_0 :J0_6_0 :J0_8_0 :J0_8_1 :J0_10_0 :J0_17_0 :J0_19_0 :J0_19_1 :J0_21_0 :J0_c2_0 :J0_c3_0"/>
    <junction id=":J0_29_0" type="internal" x="-4.16" y="-7.90" incLanes=":J0_16_0" intLanes=":J0_2_0 :J0_10_0 :J0_18_0 :J0_c2_0 :J0_c3_0"/>
    <junction id=":J0_30_0" type="internal" x="-2.87" y="-6.58" incLanes=":J0_18_0 W2J0_1" intLanes=":J0_2_0 :J0_10_0 :J0_16_0 :J0_17_0 :J0_c2_0 :J0_c3_0"/>
    <junction id=":J0_31_0" type="internal" x="-3.59" y="-0.88" incLanes=":J0_21_0 J12J0_1 J12J0_2 J12J0_3" intLanes=":J0_2_0 :J0_3_0 :J0_3_1 :J0_5_0 :J0_6_0 :J0_7_0 :J0_8_0 :J0_8_1 :J0_13_0 :J0_14_0 :J0_14_1 :J0_c0_0 :J0_c3_0"/>
    <junction id=":J1_22_0" type="internal" x="197.30" y="9.94" incLanes=":J1_0_0" intLanes=":J1_6_0 :J1_8_0 :J1_8_1 :J1_14_0 :J1_14_1 :J1_c0_0 :J1_c3_0"/>
    <junction id=":J1_22_1" type="internal" x="197.30" y="6.98" incLanes=":J1_0_1" intLanes=":J1_6_0 :J1_8_0 :J1_8_1 :J1_14_0 :J1_14_1 :J1_c0_0 :J1_c3_0"/>
    <junction id=":J1_23_0" type="internal" x="200.00" y="5.64" incLanes=":J1_3_0 J1S2J1_1" intLanes=":J1_6_0 :J1_8_0 :J1_8_1 :J1_10_0 :J1_11_0 :J1_11_1 :J1_13_0 :J1_14_0 :J1_17_0 :J1_19_0 :J1_19_1 :J1_21_0 :J1_c0_0 :J1_c1_0"/>
    <junction id=":J1_23_1" type="internal" x="199.07" y="5.58" incLanes=":J1_3_1 J1S2J1_1" intLanes=":J1_6_0 :J1_8_0 :J1_8_1 :J1_10_0 :J1_11_0 :J1_11_1 :J1_13_0 :J1_14_0 :J1_17_0 :J1_19_0 :J1_19_1 :J1_21_0 :J1_c0_0 :J1_c1_0"/>
    <junction id=":J1_24_0" type="internal" x="204.16" y="7.90" incLanes=":J1_5_0" intLanes=":J1_7_0 :J1_13_0 :J1_21_0 :J1_c0_0 :J1_c1_0"/>
    <junction id=":J1_25_0" type="internal" x="202.88" y="6.58" incLanes=":J1_7_0 J22J1_1" intLanes=":J1_5_0 :J1_6_0 :J1_13_0 :J1_21_0 :J1_c0_0 :J1_c1_0"/>
    <junction id=":J1_26_0" type="internal" x="203.59" y="0.88" incLanes=":J1_10_0 J02J1_1 J02J1_2 J02J1_3" intLanes=":J1_2_0 :J1_3_0 :J1_3_1 :J1_13_0 :J1_14_0 :J1_14_1 :J1_16_0 :J1_17_0 :J1_18_0 :J1_19_0 :J1_19_1 :J1_c1_0 :J1_c2_0"/>
    <junction id=":J1_27_0" type="internal" x="202.70" y="-9.94" incLanes=":J1_11_0" intLanes=":J1_3_0 :J1_3_1 :J1_17_0 :J1_19_0 :J1_19_1 :J1_c1_0 :J1_c2_0"/>
    <junction id=":J1_27_1" type="internal" x="202.70" y="-6.98" incLanes=":J1_11_1" intLanes=":J1_3_0 :J1_3_1 :J1_17_0 :J1_19_0 :J1_19_1 :J1_c1_0 :J1_c2_0"/>
    <junction id=":J1_28_0" type="internal" x="200.00" y="-5.64" incLanes=":J1_14_0 J1N2J1_1" intLanes=":J1_0_0 :J1_0_1 :J1_2_0 :J1_3_0 :J1_6_0 :J1_8_0 :J1_8_1 :J1_10_0 :J1_17_0 :J1_19_0 :J1_19_1 :J1_21_0 :J1_c2_0 :J1_c3_0"/>
    <junction id=":J1_28_1" type="internal" x="200.93" y="-5.58" incLanes=":J1_14_1 J1N2J1_1" intLanes=":J1_0_0 :J1_0_1 :J1_2_0 :J1_3_0 :J1_6_0 :J1_8_0 :J1_8_1 :J1_10_0 :J1_17_0 :J1_19_0 :J1_19_1 :J1_21_0 :J1_c2_0 :J1_c3_0"/>
    <junction id=":J1_29_0" type="internal" x="195.84" y="-7.90" incLanes=":J1_16_0" intLanes=":J1_2_0 :J1_10_0 :J1_18_0 :J1_c2_0 :J1_c3_0"/>
    <junction id=":J1_30_0" type="internal" x="197.12" y="-6.58" incLanes=":J1_18_0 J02J1_1" intLanes=":J1_2_0 :J1_10_0 :J1_16_0 :J1_17_0 :J1_c2_0 :J1_c3_0"/>
    <junction id=":J1_31_0" type="internal" x="196.41" y="-0.88" incLanes=":J1_21_0 J22J1_1 J22J1_2 J22J1_3" intLanes=":J1_2_0 :J1_3_0 :J1_3_1 :J1_5_0 :J1_6_0 :J1_7_0 :J1_8_0 :J1_8_1 :J1_13_0 :J1_14_0 :J1_14_1 :J1_c0_0 :J1_c3_0"/>
    <junction id=":J2_22_0" type="internal" x="397.30" y="9.94" incLanes=":J2_0_0" intLanes=":J2_6_0 :J2_8_0 :J2_8_1 :J2_14_0 :J2_14_1 :J2_c0_0 :J2_c3_0"/>
    <junction id=":J2_22_1" type="internal" x="397.30" y="6.98" incLanes=":J2_0_1" intLanes=":J2_6_0 :J2_8_0 :J2_8_1 :J2_14_0 :J2_14_1 :J2_c0_0 :J2_c3_0"/>
    <junction id=":J2_23_0" type="internal" x="400.00" y="5.64" incLanes=":J2_3_0 J2S2J2_1" intLanes=":J2_6_0 :J2_8_0 :J2_8_1 :J2_10_0 :J2_11_0 :J2_11_1 :J2_13_0 :J2_14_0 :J2_17_0 :J2_19_0 :J2_19_1 :J2_21_0 :J2_c0_0 :J2_c1_0"/>
    <junction id=":J2_23_1" type="internal" x="399.07" y="5.58" incLanes=":J2_3_1 J2S2J2_1" intLanes=":J2_6_0 :J2_8_0 :J2_8_1 :J2_10_0 :J2_11_0 :J2_11_1 :J2_13_0 :J2_14_0 :J2_17_0 :J2_19_0 :J2_19_1 :J2_21_0 :J2_c0_0 :J2_c1_0"/>
    <junction id=":J2_24_0" type="internal" x="404.16" y="7.90" incLanes=":J2_5_0" intLanes=":J2_7_0 :J2_13_0 :J2_21_0 :J2_c0_0 :J2_c1_0"/>
    <junction id=":J2_25_0" type="internal" x="402.88" y="6.58" incLanes=":J2_7_0 E2J2_1" intLanes=":J2_5_0 :J2_6_0 :J2_13_0 :J2_21_0 :J2_c0_0 :J2_c1_0"/>
    <junction id=":J2_26_0" type="internal" x="403.59" y="0.88" incLanes=":J2_10_0 J12J2_1 J12J2_2 J12J2_3" intLanes=":J2_2_0 :J2_3_0 :J2_3_1 :J2_13_0 :J2_14_0 :J2_14_1 :J2_16_0 :J2_17_0 :J2_18_0 :J2_19_0 :J2_19_1 :J2_c1_0 :J2_c2_0"/>
    <junction id=":J2_27_0" type="internal" x="402.70" y="-9.94" incLanes=":J2_11_0" intLanes=":J2_3_0 :J2_3_1 :J2_17_0 :J2_19_0 :J2_19_1 :J2_c1_0 :J2_c2_0"/>
    <junction id=":J2_27_1" type="internal" x="402.70" y="-6.98" incLanes=":J2_11_1" intLanes=":J2_3_0 :J2_3_1 :J2_17_0 :J2_19_0 :J2_19_1 :J2_c1_0 :J2_c2_0"/>
    <junction id=":J2_28_0" type="internal" x="400.00" y="-5.64" incLanes=":J2_14_0 J2N2J2_1" intLanes=":J2_0_0 :J2_0_1 :J2_2_0 :J2_3_0 :J2_6_0 :J2_8_0 :J2_8_1 :J2_10_0 :J2_17_0 :J2_19_0 :J2_19_1 :J2_21_0 :J2_c2_0 :J2_c3_0"/>
    <junction id=":J2_28_1" type="internal" x="400.93" y="-5.58" incLanes=":J2_14_1 J2N2J2_1" intLanes=":J2_0_0 :J2_0_1 :J2_2_0 :J2_3_0 :J2_6_0 :J2_8_0 :J2_8_1 :J2_10_0 :J2_17_0 :J2_19_0 :J2_19_1 :J2_21_0 :J2_c2_0 :J2_c3_0"/>
    <junction id=":J2_29_0" type="internal" x="395.84" y="-7.90" incLanes=":J2_16_0" intLanes=":J2_2_0 :J2_10_0 :J2_18_0 :J2_c2_0 :J2_c3_0"/>
    <junction id=":J2_30_0" type="internal" x="397.12" y="-6.58" incLanes=":J2_18_0 J12J2_1" intLanes=":J2_2_0 :J2_10_0 :J2_16_0 :J2_17_0 :J2_c2_0 :J2_c3_0"/>
    <junction id=":J2_31_0" type="internal" x="396.41" y="-0.88" incLanes=":J2_21_0 E2J2_1 E2J2_2 E2J2_3" intLanes=":J2_2_0 :J2_3_0 :J2_3_1 :J2_5_0 :J2_6_0 :J2_7_0 :J2_8_0 :J2_8_1 :J2_13_0 :J2_14_0 :J2_14_1 :J2_c0_0 :J2_c3_0"/>

    <connection from="E2J2" to="J22J2N" fromLane="1" toLane="1" via=":J2_5_0" tl="J2" linkIndex="5" dir="r" state="o"/>
    <connection from="E2J2" to="J22J1" fromLane="1" toLane="1" via=":J2_6_0" tl="J2" linkIndex="6" dir="s" state="o"/>
    <connection from="E2J2" to="J22J2N" fromLane="2" toLane="1" via=":J2_7_0" tl="J2" linkIndex="7" dir="r" state="o"/>
    <connection from="E2J2" to="J22J1" fromLane="2" toLane="2" via=":J2_8_0" tl="J2" linkIndex="8" dir="s" state="o"/>
    <connection from="E2J2" to="J22J1" fromLane="3" toLane="3" via=":J2_8_1" tl="J2" linkIndex="9" dir="s" state="o"/>
    <connection from="E2J2" to="J22J2S" fromLane="3" toLane="1" via=":J2_10_0" tl="J2" linkIndex="10" dir="l" state="o"/>
    <connection from="J02J1" to="J12J1S" fromLane="1" toLane="1" via=":J1_16_0" tl="J1" linkIndex="16" dir="r" state="o"/>
    <connection from="J02J1" to="J12J2" fromLane="1" toLane="1" via=":J1_17_0" tl="J1" linkIndex="17" dir="s" state="o"/>
    <connection from="J02J1" to="J12J1S" fromLane="2" toLane="1" via=":J1_18_0" tl="J1" linkIndex="18" dir="r" state="o"/>
    <connection from="J02J1" to="J12J2" fromLane="2" toLane="2" via=":J1_19_0" tl="J1" linkIndex="19" dir="s" state="o"/>
    <connection from="J02J1" to="J12J2" fromLane="3" toLane="3" via=":J1_19_1" tl="J1" linkIndex="20" dir="s" state="o"/>
    <connection from="J02J1" to="J12J1N" fromLane="3" toLane="1" via=":J1_21_0" tl="J1" linkIndex="21" dir="l" state="o"/>
    <connection from="J0N2J0" to="J02W" fromLane="1" toLane="1" via=":J0_0_0" tl="J0" linkIndex="0" dir="r" state="o"/>
    <connection from="J0N2J0" to="J02W" fromLane="1" toLane="2" via=":J0_0_1" tl="J0" linkIndex="1" dir="r" state="o"/>
    <connection from="J0N2J0" to="J02J0S" fromLane="1" toLane="1" via=":J0_2_0" tl="J0" linkIndex="2" dir="s" state="o"/>
    <connection from="J0N2J0" to="J02J1" fromLane="1" toLane="1" via=":J0_3_0" tl="J0" linkIndex="3" dir="l" state="o"/>
    <connection from="J0N2J0" to="J02J1" fromLane="1" toLane="3" via=":J0_3_1" tl="J0" linkIndex="4" dir="l" state="o"/>
    <connection from="J0S2J0" to="J02J1" fromLane="1" toLane="1" via=":J0_11_0" tl="J0" linkIndex="11" dir="r" state="o"/>
    <connection from="J0S2J0" to="J02J1" fromLane="1" toLane="2" via=":J0_11_1" tl="J0" linkIndex="12" dir="r" state="o"/>
    <connection from="J0S2J0" to="J02J0N" fromLane="1" toLane="1" via=":J0_13_0" tl="J0" linkIndex="13" dir="s" state="o"/>
    <connection from="J0S2J0" to="J02W" fromLane="1" toLane="1" via=":J0_14_0" tl="J0" linkIndex="14" dir="l" state="o"/>
    <connection from="J0S2J0" to="J02W" fromLane="1" toLane="3" via=":J0_14_1" tl="J0" linkIndex="15" dir="l" state="o"/>
    <connection from="J12J0" to="J02J0N" fromLane="1" toLane="1" via=":J0_5_0" tl="J0" linkIndex="5" dir="r" state="o"/>
    <connection from="J12J0" to="J02W" fromLane="1" toLane="1" via=":J0_6_0" tl="J0" linkIndex="6" dir="s" state="o"/>
    <connection from="J12J0" to="J02J0N" fromLane="2" toLane="1" via=":J0_7_0" tl="J0" linkIndex="7" dir="r" state="o"/>
    <connection from="J12J0" to="J02W" fromLane="2" toLane="2" via=":J0_8_0" tl="J0" linkIndex="8" dir="s" state="o"/>
    <connection from="J12J0" to="J02W" fromLane="3" toLane="3" via=":J0_8_1" tl="J0" linkIndex="9" dir="s" state="o"/>
    <connection from="J12J0" to="J02J0S" fromLane="3" toLane="1" via=":J0_10_0" tl="J0" linkIndex="10" dir="l" state="o"/>
    <connection from="J12J2" to="J22J2S" fromLane="1" toLane="1" via=":J2_16_0" tl="J2" linkIndex="16" dir="r" state="o"/>
    <connection from="J12J2" to="J22E" fromLane="1" toLane="1" via=":J2_17_0" tl="J2" linkIndex="17" dir="s" state="o"/>
    <connection from="J12J2" to="J22J2S" fromLane="2" toLane="1" via=":J2_18_0" tl="J2" linkIndex="18" dir="r" state="o"/>
    <connection from="J12J2" to="J22E" fromLane="2" toLane="2" via=":J2_19_0" tl="J2" linkIndex="19" dir="s" state="o"/>
    <connection from="J12J2" to="J22E" fromLane="3" toLane="3" via=":J2_19_1" tl="J2" linkIndex="20" dir="s" state="o"/>
    <connection from="J12J2" to="J22J2N" fromLane="3" toLane="1" via=":J2_21_0" tl="J2" linkIndex="21" dir="l" state="o"/>
    <connection from="J1N2J1" to="J12J0" fromLane="1" toLane="1" via=":J1_0_0" tl="J1" linkIndex="0" dir="r" state="o"/>
    <connection from="J1N2J1" to="J12J0" fromLane="1" toLane="2" via=":J1_0_1" tl="J1" linkIndex="1" dir="r" state="o"/>
    <connection from="J1N2J1" to="J12J1S" fromLane="1" toLane="1" via=":J1_2_0" tl="J1" linkIndex="2" dir="s" state="o"/>
    <connection from="J1N2J1" to="J12J2" fromLane="1" toLane="1" via=":J1_3_0" tl="J1" linkIndex="3" dir="l" state="o"/>
    <connection from="J1N2J1" to="J12J2" fromLane="1" toLane="3" via=":J1_3_1" tl="J1" linkIndex="4" dir="l" state="o"/>
    <connection from="J1S2J1" to="J12J2" fromLane="1" toLane="1" via=":J1_11_0" tl="J1" linkIndex="11" dir="r" state="o"/>
    <connection from="J1S2J1" to="J12J2" fromLane="1" toLane="2" via=":J1_11_1" tl="J1" linkIndex="12" dir="r" state="o"/>
    <connection from="J1S2J1" to="J12J1N" fromLane="1" toLane="1" via=":J1_13_0" tl="J1" linkIndex="13" dir="s" state="o"/>
    <connection from="J1S2J1" to="J12J0" fromLane="1" toLane="1" via=":J1_14_0" tl="J1" linkIndex="14" dir="l" state="o"/>
    <connection from="J1S2J1" to="J12J0" fromLane="1" toLane="3" via=":J1_14_1" tl="J1" linkIndex="15" dir="l" state="o"/>
    <connection from="J22J1" to="J12J1N" fromLane="1" toLane="1" via=":J1_5_0" tl="J1" linkIndex="5" dir="r" state="o"/>
    <connection from="J22J1" to="J12J0" fromLane="1" toLane="1" via=":J1_6_0" tl="J1" linkIndex="6" dir="s" state="o"/>
    <connection from="J22J1" to="J12J1N" fromLane="2" toLane="1" via=":J1_7_0" tl="J1" linkIndex="7" dir="r" state="o"/>
    <connection from="J22J1" to="J12J0" fromLane="2" toLane="2" via=":J1_8_0" tl="J1" linkIndex="8" dir="s" state="o"/>
    <connection from="J22J1" to="J12J0" fromLane="3" toLane="3" via=":J1_8_1" tl="J1" linkIndex="9" dir="s" state="o"/>
    <connection from="J22J1" to="J12J1S" fromLane="3" toLane="1" via=":J1_10_0" tl="J1" linkIndex="10" dir="l" state="o"/>
    <connection from="J2N2J2" to="J22J1" fromLane="1" toLane="1" via=":J2_0_0" tl="J2" linkIndex="0" dir="r" state="o"/>
    <connection from="J2N2J2" to="J22J1" fromLane="1" toLane="2" via=":J2_0_1" tl="J2" linkIndex="1" dir="r" state="o"/>
    <connection from="J2N2J2" to="J22J2S" fromLane="1" toLane="1" via=":J2_2_0" tl="J2" linkIndex="2" dir="s" state="o"/>
    <connection from="J2N2J2" to="J22E" fromLane="1" toLane="1" via=":J2_3_0" tl="J2" linkIndex="3" dir="l" state="o"/>
    <connection from="J2N2J2" to="J22E" fromLane="1" toLane="3" via=":J2_3_1" tl="J2" linkIndex="4" dir="l" state="o"/>
    <connection from="J2S2J2" to="J22E" fromLane="1" toLane="1" via=":J2_11_0" tl="J2" linkIndex="11" dir="r" state="o"/>
    <connection from="J2S2J2" to="J22E" fromLane="1" toLane="2" via=":J2_11_1" tl="J2" linkIndex="12" dir="r" state="o"/>
    <connection from="J2S2J2" to="J22J2N" fromLane="1" toLane="1" via=":J2_13_0" tl="J2" linkIndex="13" dir="s" state="o"/>
    <connection from="J2S2J2" to="J22J1" fromLane="1" toLane="1" via=":J2_14_0" tl="J2" linkIndex="14" dir="l" state="o"/>
    <connection from="J2S2J2" to="J22J1" fromLane="1" toLane="3" via=":J2_14_1" tl="J2" linkIndex="15" dir="l" state="o"/>
    <connection from="W2J0" to="J02J0S" fromLane="1" toLane="1" via=":J0_16_0" tl="J0" linkIndex="16" dir="r" state="o"/>
    <connection from="W2J0" to="J02J1" fromLane="1" toLane="1" via=":J0_17_0" tl="J0" linkIndex="17" dir="s" state="o"/>
    <connection from="W2J0" to="J02J0S" fromLane="2" toLane="1" via=":J0_18_0" tl="J0" linkIndex="18" dir="r" state="o"/>
    <connection from="W2J0" to="J02J1" fromLane="2" toLane="2" via=":J0_19_0" tl="J0" linkIndex="19" dir="s" state="o"/>
    <connection from="W2J0" to="J02J1" fromLane="3" toLane="3" via=":J0_19_1" tl="J0" linkIndex="20" dir="s" state="o"/>
    <connection from="W2J0" to="J02J0N" fromLane="3" toLane="1" via=":J0_21_0" tl="J0" linkIndex="21" dir="l" state="o"/>

    <connection from=":J0_0" to="J02W" fromLane="0" toLane="1" via=":J0_22_0" dir="r" state="m"/>
    <connection from=":J0_22" to="J02W" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J0_0" to="J02W" fromLane="1" toLane="2" via=":J0_22_1" dir="r" state="m"/>
    <connection from=":J0_22" to="J02W" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":J0_2" to="J02J0S" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J0_3" to="J02J1" fromLane="0" toLane="1" via=":J0_23_0" dir="l" state="m"/>
    <connection from=":J0_23" to="J02J1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J0_3" to="J02J1" fromLane="1" toLane="3" via=":J0_23_1" dir="l" state="m"/>
    <connection from=":J0_23" to="J02J1" fromLane="1" toLane="3" dir="l" state="m"/>
    <connection from=":J0_5" to="J02J0N" fromLane="0" toLane="1" via=":J0_24_0" dir="r" state="m"/>
    <connection from=":J0_24" to="J02J0N" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J0_6" to="J02W" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J0_7" to="J02J0N" fromLane="0" toLane="1" via=":J0_25_0" dir="r" state="m"/>
    <connection from=":J0_25" to="J02J0N" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J0_8" to="J02W" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":J0_8" to="J02W" fromLane="1" toLane="3" dir="s" state="M"/>
    <connection from=":J0_10" to="J02J0S" fromLane="0" toLane="1" via=":J0_26_0" dir="l" state="m"/>
    <connection from=":J0_26" to="J02J0S" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J0_11" to="J02J1" fromLane="0" toLane="1" via=":J0_27_0" dir="r" state="m"/>
    <connection from=":J0_27" to="J02J1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J0_11" to="J02J1" fromLane="1" toLane="2" via=":J0_27_1" dir="r" state="m"/>
    <connection from=":J0_27" to="J02J1" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":J0_13" to="J02J0N" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J0_14" to="J02W" fromLane="0" toLane="1" via=":J0_28_0" dir="l" state="m"/>
    <connection from=":J0_28" to="J02W" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J0_14" to="J02W" fromLane="1" toLane="3" via=":J0_28_1" dir="l" state="m"/>
    <connection from=":J0_28" to="J02W" fromLane="1" toLane="3" dir="l" state="m"/>
    <connection from=":J0_16" to="J02J0S" fromLane="0" toLane="1" via=":J0_29_0" dir="r" state="m"/>
    <connection from=":J0_29" to="J02J0S" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J0_17" to="J02J1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J0_18" to="J02J0S" fromLane="0" toLane="1" via=":J0_30_0" dir="r" state="m"/>
    <connection from=":J0_30" to="J02J0S" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J0_19" to="J02J1" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":J0_19" to="J02J1" fromLane="1" toLane="3" dir="s" state="M"/>
    <connection from=":J0_21" to="J02J0N" fromLane="0" toLane="1" via=":J0_31_0" dir="l" state="m"/>
    <connection from=":J0_31" to="J02J0N" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J1_0" to="J12J0" fromLane="0" toLane="1" via=":J1_22_0" dir="r" state="m"/>
    <connection from=":J1_22" to="J12J0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J1_0" to="J12J0" fromLane="1" toLane="2" via=":J1_22_1" dir="r" state="m"/>
    <connection from=":J1_22" to="J12J0" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":J1_2" to="J12J1S" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_3" to="J12J2" fromLane="0" toLane="1" via=":J1_23_0" dir="l" state="m"/>
    <connection from=":J1_23" to="J12J2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J1_3" to="J12J2" fromLane="1" toLane="3" via=":J1_23_1" dir="l" state="m"/>
    <connection from=":J1_23" to="J12J2" fromLane="1" toLane="3" dir="l" state="m"/>
    <connection from=":J1_5" to="J12J1N" fromLane="0" toLane="1" via=":J1_24_0" dir="r" state="m"/>
    <connection from=":J1_24" to="J12J1N" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J1_6" to="J12J0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_7" to="J12J1N" fromLane="0" toLane="1" via=":J1_25_0" dir="r" state="m"/>
    <connection from=":J1_25" to="J12J1N" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J1_8" to="J12J0" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":J1_8" to="J12J0" fromLane="1" toLane="3" dir="s" state="M"/>
    <connection from=":J1_10" to="J12J1S" fromLane="0" toLane="1" via=":J1_26_0" dir="l" state="m"/>
    <connection from=":J1_26" to="J12J1S" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J1_11" to="J12J2" fromLane="0" toLane="1" via=":J1_27_0" dir="r" state="m"/>
    <connection from=":J1_27" to="J12J2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J1_11" to="J12J2" fromLane="1" toLane="2" via=":J1_27_1" dir="r" state="m"/>
    <connection from=":J1_27" to="J12J2" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":J1_13" to="J12J1N" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_14" to="J12J0" fromLane="0" toLane="1" via=":J1_28_0" dir="l" state="m"/>
    <connection from=":J1_28" to="J12J0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J1_14" to="J12J0" fromLane="1" toLane="3" via=":J1_28_1" dir="l" state="m"/>
    <connection from=":J1_28" to="J12J0" fromLane="1" toLane="3" dir="l" state="m"/>
    <connection from=":J1_16" to="J12J1S" fromLane="0" toLane="1" via=":J1_29_0" dir="r" state="m"/>
    <connection from=":J1_29" to="J12J1S" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J1_17" to="J12J2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_18" to="J12J1S" fromLane="0" toLane="1" via=":J1_30_0" dir="r" state="m"/>
    <connection from=":J1_30" to="J12J1S" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J1_19" to="J12J2" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":J1_19" to="J12J2" fromLane="1" toLane="3" dir="s" state="M"/>
    <connection from=":J1_21" to="J12J1N" fromLane="0" toLane="1" via=":J1_31_0" dir="l" state="m"/>
    <connection from=":J1_31" to="J12J1N" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J2_0" to="J22J1" fromLane="0" toLane="1" via=":J2_22_0" dir="r" state="m"/>
    <connection from=":J2_22" to="J22J1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_0" to="J22J1" fromLane="1" toLane="2" via=":J2_22_1" dir="r" state="m"/>
    <connection from=":J2_22" to="J22J1" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":J2_2" to="J22J2S" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_3" to="J22E" fromLane="0" toLane="1" via=":J2_23_0" dir="l" state="m"/>
    <connection from=":J2_23" to="J22E" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J2_3" to="J22E" fromLane="1" toLane="3" via=":J2_23_1" dir="l" state="m"/>
    <connection from=":J2_23" to="J22E" fromLane="1" toLane="3" dir="l" state="m"/>
    <connection from=":J2_5" to="J22J2N" fromLane="0" toLane="1" via=":J2_24_0" dir="r" state="m"/>
    <connection from=":J2_24" to="J22J2N" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_6" to="J22J1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_7" to="J22J2N" fromLane="0" toLane="1" via=":J2_25_0" dir="r" state="m"/>
    <connection from=":J2_25" to="J22J2N" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_8" to="J22J1" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":J2_8" to="J22J1" fromLane="1" toLane="3" dir="s" state="M"/>
    <connection from=":J2_10" to="J22J2S" fromLane="0" toLane="1" via=":J2_26_0" dir="l" state="m"/>
    <connection from=":J2_26" to="J22J2S" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J2_11" to="J22E" fromLane="0" toLane="1" via=":J2_27_0" dir="r" state="m"/>
    <connection from=":J2_27" to="J22E" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_11" to="J22E" fromLane="1" toLane="2" via=":J2_27_1" dir="r" state="m"/>
    <connection from=":J2_27" to="J22E" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":J2_13" to="J22J2N" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_14" to="J22J1" fromLane="0" toLane="1" via=":J2_28_0" dir="l" state="m"/>
    <connection from=":J2_28" to="J22J1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J2_14" to="J22J1" fromLane="1" toLane="3" via=":J2_28_1" dir="l" state="m"/>
    <connection from=":J2_28" to="J22J1" fromLane="1" toLane="3" dir="l" state="m"/>
    <connection from=":J2_16" to="J22J2S" fromLane="0" toLane="1" via=":J2_29_0" dir="r" state="m"/>
    <connection from=":J2_29" to="J22J2S" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_17" to="J22E" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_18" to="J22J2S" fromLane="0" toLane="1" via=":J2_30_0" dir="r" state="m"/>
    <connection from=":J2_30" to="J22J2S" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_19" to="J22E" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":J2_19" to="J22E" fromLane="1" toLane="3" dir="s" state="M"/>
    <connection from=":J2_21" to="J22J2N" fromLane="0" toLane="1" via=":J2_31_0" dir="l" state="m"/>
    <connection from=":J2_31" to="J22J2N" fromLane="0" toLane="1" dir="l" state="m"/>

    <connection from=":E_w0" to="E2J2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J22E" to=":E_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_c0" to=":J0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_c1" to=":J0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_c2" to=":J0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_c3" to=":J0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_w0" to=":J0_c3" fromLane="0" toLane="0" tl="J0" linkIndex="25" dir="s" state="M"/>
    <connection from=":J0_w0" to="J02W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0N2J0" to=":J0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_w1" to=":J0_c0" fromLane="0" toLane="0" tl="J0" linkIndex="22" dir="s" state="M"/>
    <connection from=":J0_w1" to="J02J0N" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J12J0" to=":J0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_w2" to=":J0_c1" fromLane="0" toLane="0" tl="J0" linkIndex="23" dir="s" state="M"/>
    <connection from=":J0_w2" to="J02J1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0S2J0" to=":J0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_w3" to=":J0_c2" fromLane="0" toLane="0" tl="J0" linkIndex="24" dir="s" state="M"/>
    <connection from=":J0_w3" to="J02J0S" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="W2J0" to=":J0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0N_w0" to="J0N2J0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J02J0N" to=":J0N_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0S_w0" to="J0S2J0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J02J0S" to=":J0S_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_c0" to=":J1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_c1" to=":J1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_c2" to=":J1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_c3" to=":J1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_w0" to=":J1_c3" fromLane="0" toLane="0" tl="J1" linkIndex="25" dir="s" state="M"/>
    <connection from=":J1_w0" to="J12J0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1N2J1" to=":J1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_w1" to=":J1_c0" fromLane="0" toLane="0" tl="J1" linkIndex="22" dir="s" state="M"/>
    <connection from=":J1_w1" to="J12J1N" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J22J1" to=":J1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_w2" to=":J1_c1" fromLane="0" toLane="0" tl="J1" linkIndex="23" dir="s" state="M"/>
    <connection from=":J1_w2" to="J12J2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1S2J1" to=":J1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_w3" to=":J1_c2" fromLane="0" toLane="0" tl="J1" linkIndex="24" dir="s" state="M"/>
    <connection from=":J1_w3" to="J12J1S" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J02J1" to=":J1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1N_w0" to="J1N2J1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J12J1N" to=":J1N_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1S_w0" to="J1S2J1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J12J1S" to=":J1S_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_c0" to=":J2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_c1" to=":J2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_c2" to=":J2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_c3" to=":J2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_w0" to=":J2_c3" fromLane="0" toLane="0" tl="J2" linkIndex="25" dir="s" state="M"/>
    <connection from=":J2_w0" to="J22J1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2N2J2" to=":J2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_w1" to=":J2_c0" fromLane="0" toLane="0" tl="J2" linkIndex="22" dir="s" state="M"/>
    <connection from=":J2_w1" to="J22J2N" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E2J2" to=":J2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_w2" to=":J2_c1" fromLane="0" toLane="0" tl="J2" linkIndex="23" dir="s" state="M"/>
    <connection from=":J2_w2" to="J22E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2S2J2" to=":J2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_w3" to=":J2_c2" fromLane="0" toLane="0" tl="J2" linkIndex="24" dir="s" state="M"/>
    <connection from=":J2_w3" to="J22J2S" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J12J2" to=":J2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2N_w0" to="J2N2J2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J22J2N" to=":J2N_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2S_w0" to="J2S2J2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J22J2S" to=":J2S_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":W_w0" to="W2J0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J02W" to=":W_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
