<?xml version="1.0" encoding="UTF-8"?>
<!-- main: 1 car lane of 3.3 m + bike lane + sidewalk per direction, 40 km/h; side: 30 km/h, lower priority -->
<types>
    <type id="main" numLanes="1" speed="11.11" width="3.3" priority="3" sidewalkWidth="2.0" bikeLaneWidth="1.5"/>
    <type id="side" numLanes="1" speed="8.33" width="3.2" priority="1" sidewalkWidth="2.0"/>
</types>
