id: syn-4583
topology: FULL+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: '13_32:15'
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_32.bvh
  frame: 15
nodes:
- {id: 0, label: LEG_B, length: 0.342426112277496, volume: 0.207487091222031, height: 0.2228533244236552}
- {id: 1, label: FULL, length: 0.3195859732169574, volume: 0.6017211703958691, height: 0.753073410607657}
- {id: 2, label: LEG_A, length: 0.33798791450554666, volume: 0.1907917383820998, height: 0.2231874373538256}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
