<?xml version="1.0" encoding="UTF-8"?>
<!-- urban arm: 2 car lanes of 3.2 m, a 1.5 m bike lane and a 2.0 m sidewalk per direction; 40 km/h -->
<types>
    <type id="arm" numLanes="2" speed="11.11" width="3.2" priority="2" sidewalkWidth="2.0" bikeLaneWidth="1.5"/>
</types>
