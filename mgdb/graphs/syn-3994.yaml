id: syn-3994
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:270
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 270
nodes:
- {id: 0, label: ARM_A, length: 0.18432229843879833, volume: 0.10093209054593875,
  height: 0.6857142857142857}
- {id: 1, label: HEAD, length: 0.08460629761821108, volume: 0.1267643142476698, height: 0.9061224489795919}
- {id: 2, label: BODY, length: 0.09831347880627875, volume: 0.2319573901464714, height: 0.6722689075630253}
- {id: 3, label: ARM_B, length: 0.1610527176548274, volume: 0.09201065246338216, height: 0.8154285714285714}
- {id: 4, label: LEG_A, length: 0.2390333662051263, volume: 0.2193075898801598, height: 0.2988721804511278}
- {id: 5, label: LEG_B, length: 0.2326718412767582, volume: 0.2290279627163782, height: 0.27177700348432055}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
