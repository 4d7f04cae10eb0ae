<?xml version="1.0" encoding="UTF-8"?>
<!-- main: 2 car lanes + bike lane + sidewalk per direction, 50 km/h; side: 1 lane + sidewalk, 30 km/h -->
<types>
    <type id="main" numLanes="2" speed="13.89" width="3.2" priority="3" sidewalkWidth="2.5" bikeLaneWidth="1.5"/>
    <type id="side" numLanes="1" speed="8.33" width="3.2" priority="1" sidewalkWidth="2.0"/>
</types>
