id: syn-2396
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+knee_raised_l+walk_r+reach_side_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: knee_raised_l
  left_arm_pose: walk_r
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.17178728448915612, volume: 0.09838428278843965,
  height: 0.7837606837606836}
- {id: 1, label: BODY, length: 0.07317352477874298, volume: 0.14344231206857316, height: 0.6724664224664224}
- {id: 2, label: UNLABELED, length: 0.01420653913122353, volume: 0.008950921641508004,
  height: 0.7692307692307692}
- {id: 3, label: HEAD, length: 0.09315900620192798, volume: 0.14298718045968292, height: 0.8910256410256411}
- {id: 4, label: LEG_A, length: 0.25896072832441364, volume: 0.27338238640673596,
  height: 0.2824001395429967}
- {id: 5, label: ARM_A, length: 0.16749718010810216, volume: 0.13031935067890466,
  height: 0.6831501831501832}
- {id: 6, label: LEG_A, length: 0.0809217461096008, volume: 0.12106500796480316, height: 0.5644078144078144}
- {id: 7, label: LEG_B, length: 0.14029399085683278, volume: 0.0814685579913525, height: 0.41128205128205125}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 5]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 7]
