id: syn-1962
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+squat+walk_r+upper_arms_on_body
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: squat
  left_arm_pose: walk_r
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.11904711574201335, volume: 0.10218787984025005,
  height: 0.6333045729076792}
- {id: 1, label: LEG_A, length: 0.2623235973207173, volume: 0.2653238409446085, height: 0.2530987604958017}
- {id: 2, label: LOWBODY, length: 0.06477440712351741, volume: 0.11460322972738324,
  height: 0.5901639344262295}
- {id: 3, label: BODY, length: 0.02564359709616597, volume: 0.020923771488105574,
  height: 0.7147540983606558}
- {id: 4, label: LEG_A, length: 0.09901030030851252, volume: 0.16678242750477515,
  height: 0.4120218579234973}
- {id: 5, label: HEAD_UPARM, length: 0.09602478588234852, volume: 0.15124153498871334,
  height: 0.8688524590163935}
- {id: 6, label: ARM_A, length: 0.17368763713910956, volume: 0.1012328529258552, height: 0.5781841109709961}
- {id: 7, label: LEG_B, length: 0.15948855938761536, volume: 0.0777044625803091, height: 0.16393442622950816}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [4, 7]
- [5, 6]
- [6, 7]
