id: syn-4194
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:480
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 480
nodes:
- {id: 0, label: ARM_A, length: 0.19020260490868798, volume: 0.09893854016511598,
  height: 0.8105036855036856}
- {id: 1, label: BODY, length: 0.11830762336959232, volume: 0.30913379635696503, height: 0.6291461916461918}
- {id: 2, label: HEAD, length: 0.07592136953433305, volume: 0.11125671602673307, height: 0.8980152027027027}
- {id: 3, label: ARM_B, length: 0.20025420235838046, volume: 0.10418031712750624,
  height: 0.7926406135865598}
- {id: 4, label: LEG_A, length: 0.20428828988852205, volume: 0.18634517101297343,
  height: 0.23076923076923078}
- {id: 5, label: LEG_B, length: 0.21102590994048423, volume: 0.19014545931070634,
  height: 0.25814275814275817}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [4, 5]
