id: syn-3090
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.19297634159951532, volume: 0.09994727724636591,
  height: 0.7488016582458867}
- {id: 1, label: LEG_B, length: 0.2424705911605879, volume: 0.24109362054681033, height: 0.4128896538535093}
- {id: 2, label: BODY, length: 0.039115322899527516, volume: 0.06582812382315283,
  height: 0.7475616752725187}
- {id: 3, label: HEAD_UPARM, length: 0.09129260365097282, volume: 0.1670558108006327,
  height: 0.8973672467648371}
- {id: 4, label: LOWBODY, length: 0.06065089820931818, volume: 0.11034119153423214,
  height: 0.6385542168674698}
- {id: 5, label: ARM_A, length: 0.10114275491962034, volume: 0.0786322211342924, height: 0.7169731557810186}
- {id: 6, label: LEG_A, length: 0.2723514875604579, volume: 0.23710175491451385, height: 0.26189372876119865}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
