id: syn-4428
topology: ARM+BODY_ARM+BODY_LEGS+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2460
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2460
nodes:
- {id: 0, label: LEG_A, length: 0.23568266928461112, volume: 0.13580090955027793,
  height: 0.20355375618533517}
- {id: 1, label: BODY_LEGS, length: 0.10089869086488368, volume: 0.2099545224861041,
  height: 0.5443376068376068}
- {id: 2, label: HEAD_UPARM, length: 0.0964169321799393, volume: 0.16510864072764023,
  height: 0.9038461538461537}
- {id: 3, label: LOWARM_A, length: 0.08374948131428253, volume: 0.08198585144012127,
  height: 0.6134122287968442}
- {id: 4, label: BODY_ARM, length: 0.08256081432409075, volume: 0.16510864072764023,
  height: 0.7243589743589742}
- {id: 5, label: LEG_B, length: 0.22278192032764604, volume: 0.1374431531076301, height: 0.20085470085470078}
- {id: 6, label: ARM_A, length: 0.17790949170454665, volume: 0.10459828196058617,
  height: 0.7340930674264008}
edges:
- [0, 1]
- [0, 5]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 6]
- [3, 4]
- [4, 6]
