<?xml version="1.0" encoding="UTF-8"?>
<!-- tjunction: an unsignalised T, main road west-east, side road to the south [m] -->
<nodes>
    <node id="C" x="0.0" y="0.0" type="priority"/>
    <node id="W" x="-120.0" y="0.0" type="priority"/>
    <node id="E" x="120.0" y="0.0" type="priority"/>
    <node id="S" x="0.0" y="-100.0" type="priority"/>
</nodes>
