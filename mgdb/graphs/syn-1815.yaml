id: syn-1815
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+squat
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.177525177545633, volume: 0.1170297204339007, height: 0.5884074941451992}
- {id: 1, label: LEG_B, length: 0.152719429236928, volume: 0.07981303465914101, height: 0.1693989071038251}
- {id: 2, label: LEG_A, length: 0.08802112420667546, volume: 0.16553487961901403,
  height: 0.40671350507416076}
- {id: 3, label: BODY, length: 0.072271610709154, volume: 0.1672105123908634, height: 0.5987509758001561}
- {id: 4, label: HEAD, length: 0.09183612901163107, volume: 0.1212628979627833, height: 0.8678881388621025}
- {id: 5, label: LEG_A, length: 0.24532933980747793, volume: 0.24984566540259281,
  height: 0.2468123861566485}
- {id: 6, label: ARM_A, length: 0.17229718948250047, volume: 0.09930328953170474,
  height: 0.616510538641686}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
