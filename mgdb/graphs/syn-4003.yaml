id: syn-4003
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:360
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 360
nodes:
- {id: 0, label: ARM_A, length: 0.1611288415628289, volume: 0.08936338473705022, height: 0.7414529914529914}
- {id: 1, label: BODY, length: 0.018824420802244397, volume: 0.018848029524186106,
  height: 0.8062678062678063}
- {id: 2, label: HEAD, length: 0.08537327399049821, volume: 0.10860682746803743, height: 0.9102564102564101}
- {id: 3, label: BODY_LEGS, length: 0.1969704723402231, volume: 0.46896006326611306,
  height: 0.5771820771820771}
- {id: 4, label: LEG_A, length: 0.20185213519567244, volume: 0.09832608409120865,
  height: 0.1693861693861694}
- {id: 5, label: ARM_B, length: 0.16547041672902635, volume: 0.11071569790431, height: 0.831111111111111}
- {id: 6, label: LEG_B, length: 0.17038043937950656, volume: 0.10517991300909449,
  height: 0.25503663003663}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
