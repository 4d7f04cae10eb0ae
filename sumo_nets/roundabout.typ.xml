<?xml version="1.0" encoding="UTF-8"?>
<!-- arm: 1 car lane + bike lane + sidewalk per direction, 40 km/h; ring: 1 wide lane (cars and bikes mix), 30 km/h -->
<types>
    <type id="arm" numLanes="1" speed="11.11" width="3.3" priority="1" sidewalkWidth="2.0" bikeLaneWidth="1.5"/>
    <type id="ring" numLanes="1" speed="8.33" width="4.5" priority="2" sidewalkWidth="2.0"/>
</types>
