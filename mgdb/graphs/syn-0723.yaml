id: syn-0723
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+squat+knee_raised_r+upper_arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: squat
  left_arm_pose: knee_raised_r
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: LEG_B, length: 0.20952545803108152, volume: 0.2191127694859038, height: 0.2476190476190477}
- {id: 1, label: ARM_B, length: 0.19316888769256363, volume: 0.15339966832504145,
  height: 0.5911306042884992}
- {id: 2, label: UNLABELED, length: 0.01689873244462839, volume: 0.009535655058043118,
  height: 0.49317738791423005}
- {id: 3, label: BODY, length: 0.06402803170933778, volume: 0.08675373134328358, height: 0.6067251461988304}
- {id: 4, label: LEG_A, length: 0.2320599572647826, volume: 0.27788142620232176, height: 0.26810616284300504}
- {id: 5, label: HEAD_UPARM, length: 0.09215915192980023, volume: 0.1607587064676617,
  height: 0.8667763157894739}
- {id: 6, label: ARM_A, length: 0.19215978092780575, volume: 0.0925580431177446, height: 0.7771381578947367}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
