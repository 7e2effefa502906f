id: syn-3112
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: kick_r
nodes:
- {id: 0, label: LEG_B, length: 0.19447268174869475, volume: 0.18751877440672873,
  height: 0.4028746565208201}
- {id: 1, label: ARM_B, length: 0.19809046796582616, volume: 0.1599579453289276, height: 0.7395136099955376}
- {id: 2, label: LEG_A, length: 0.012720485454679171, volume: 0.010363472514268548,
  height: 0.5669344042838019}
- {id: 3, label: BODY, length: 0.07563228323992668, volume: 0.1557524782216882, height: 0.6810575635876841}
- {id: 4, label: HEAD, length: 0.07571710798695394, volume: 0.11392310003003905, height: 0.9029057406094968}
- {id: 5, label: ARM_A, length: 0.20485793532991134, volume: 0.15935716431360766,
  height: 0.7319277108433738}
- {id: 6, label: LEG_A, length: 0.238509038274008, volume: 0.21312706518474017, height: 0.26193234476367006}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [5, 6]
