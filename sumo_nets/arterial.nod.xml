<?xml version="1.0" encoding="UTF-8"?>
<!-- arterial: a 700 m west-east corridor with three signalised intersections 200 m apart [m] -->
<nodes>
    <node id="W" x="-150.0" y="0.0" type="priority"/>
    <node id="J0" x="0.0" y="0.0" type="traffic_light" tlType="static"/>
    <node id="J1" x="200.0" y="0.0" type="traffic_light" tlType="static"/>
    <node id="J2" x="400.0" y="0.0" type="traffic_light" tlType="static"/>
    <node id="E" x="550.0" y="0.0" type="priority"/>
    <node id="J0N" x="0.0" y="100.0" type="priority"/>
    <node id="J0S" x="0.0" y="-100.0" type="priority"/>
    <node id="J1N" x="200.0" y="100.0" type="priority"/>
    <node id="J1S" x="200.0" y="-100.0" type="priority"/>
    <node id="J2N" x="400.0" y="100.0" type="priority"/>
    <node id="J2S" x="400.0" y="-100.0" type="priority"/>
</nodes>
