id: syn-1611
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+walk_l+reach_side_l+a_pose
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: walk_l
  left_arm_pose: reach_side_l
  right_arm_pose: a_pose
nodes:
- {id: 0, label: UNLABELED, length: 0.023713482170212512, volume: 0.002024018351099717,
  height: 0.4011627906976744}
- {id: 1, label: ARM_B, length: 0.17313725124343243, volume: 0.11010659829982458,
  height: 0.5981324876673713}
- {id: 2, label: UNLABELED, length: 0.017153087003307203, volume: 0.0005397382269599245,
  height: 0.43023255813953487}
- {id: 3, label: HEAD, length: 0.08553982110421138, volume: 0.11051140197004454, height: 0.7845203488372092}
- {id: 4, label: BODY, length: 0.09329866262809083, volume: 0.21872891647550938, height: 0.5875322997416021}
- {id: 5, label: ARM_A, length: 0.14738904155767601, volume: 0.08069086493050871,
  height: 0.8486218776916451}
- {id: 6, label: LEG_B, length: 0.22296200120842868, volume: 0.23896909998650653,
  height: 0.24339323467230448}
- {id: 7, label: LEG_A, length: 0.23680665308464088, volume: 0.23842936175954663,
  height: 0.22464126669965356}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [6, 7]
