<?xml version="1.0" encoding="UTF-8"?>
<!-- crossroad: a signalised 4-arm intersection at the origin, arms 120 m long [m] -->
<nodes>
    <node id="C" x="0.0" y="0.0" type="traffic_light" tlType="static"/>
    <node id="N" x="0.0" y="120.0" type="priority"/>
    <node id="S" x="0.0" y="-120.0" type="priority"/>
    <node id="E" x="120.0" y="0.0" type="priority"/>
    <node id="W" x="-120.0" y="0.0" type="priority"/>
</nodes>
