id: syn-4417
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2400
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2400
nodes:
- {id: 0, label: ARM_A, length: 0.14721570507208248, volume: 0.06355537827416567,
  height: 0.8129651390520954}
- {id: 1, label: LEG_A, length: 0.2417601590493777, volume: 0.2377343438372557, height: 0.2652761457109282}
- {id: 2, label: LOWBODY, length: 0.07674641225035325, volume: 0.2124717457784869,
  height: 0.668918918918919}
- {id: 3, label: LEG_B, length: 0.2566054852362384, volume: 0.23600585028586626, height: 0.27207207207207196}
- {id: 4, label: BODY, length: 0.024488847590461785, volume: 0.02512963701635421,
  height: 0.799099099099099}
- {id: 5, label: HEAD, length: 0.07107081529441063, volume: 0.11261800292514293, height: 0.9185724185724184}
- {id: 6, label: ARM_B, length: 0.1821125755070759, volume: 0.11248504188272837, height: 0.7851351351351352}
edges:
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
