<?xml version="1.0" encoding="UTF-8"?>
<!-- roundabout: a one-lane ring of radius 20 m around the origin with four arms of 100 m [m] -->
<nodes>
    <node id="RN" x="0.0" y="20.0" type="priority"/>
    <node id="RW" x="-20.0" y="0.0" type="priority"/>
    <node id="RS" x="0.0" y="-20.0" type="priority"/>
    <node id="RE" x="20.0" y="0.0" type="priority"/>
    <node id="N" x="0.0" y="120.0" type="priority"/>
    <node id="W" x="-120.0" y="0.0" type="priority"/>
    <node id="S" x="0.0" y="-120.0" type="priority"/>
    <node id="E" x="120.0" y="0.0" type="priority"/>
</nodes>
