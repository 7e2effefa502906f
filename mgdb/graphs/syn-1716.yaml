id: syn-1716
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: variant
  name: arms_forward~1-1
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: arms_forward
  jitter_deg: 10.0
nodes:
- {id: 0, label: LOWARM_A, length: 0.11266066912929643, volume: 0.022531983960282602,
  height: 0.98}
- {id: 1, label: ARM_B, length: 0.06350494685745704, volume: 0.060912736299408056,
  height: 0.8901010101010102}
- {id: 2, label: HEAD, length: 0.11098797034962046, volume: 0.13290051556234483, height: 0.9335449735449736}
- {id: 3, label: BODY, length: 0.016262597121899564, volume: 0.01766278403666221,
  height: 0.8133333333333334}
- {id: 4, label: LEG_B, length: 0.23295038582884536, volume: 0.24231430208134425,
  height: 0.3136363636363636}
- {id: 5, label: LOWBODY, length: 0.0731760659158036, volume: 0.19219018522054612,
  height: 0.6872222222222222}
- {id: 6, label: LEG_A, length: 0.23865773332846305, volume: 0.234103494367004, height: 0.28113475177304964}
- {id: 7, label: ARM_A, length: 0.15179963146861442, volume: 0.09738399847240785,
  height: 0.8145185185185188}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
