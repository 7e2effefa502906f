id: syn-1104
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+lunge_l+arms_raised+hands_on_hips
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: lunge_l
  left_arm_pose: arms_raised
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LOWARM_A, length: 0.09800687473595404, volume: 0.0798117975080596,
  height: 0.5327004219409283}
- {id: 1, label: LOWBODY, length: 0.06783517983540283, volume: 0.03746623682146903,
  height: 0.6244725738396624}
- {id: 2, label: ARM_B, length: 0.0703508738869085, volume: 0.0615143330138538, height: 0.6790235081374322}
- {id: 3, label: BODY, length: 0.021062921217712215, volume: 0.012895355929249805,
  height: 0.6518987341772152}
- {id: 4, label: LEG_B, length: 0.22758111423638167, volume: 0.22227062821294763,
  height: 0.2267675208397653}
- {id: 5, label: LOWBODY, length: 0.0685720362097443, volume: 0.13043478260869568,
  height: 0.5573839662447256}
- {id: 6, label: LEG_A, length: 0.21871682964178185, volume: 0.23080944497691036,
  height: 0.24397227245328498}
- {id: 7, label: HEAD, length: 0.06770065837702863, volume: 0.12050187331184109, height: 0.758649789029536}
- {id: 8, label: ARM_A, length: 0.16017351185908596, volume: 0.10429554761697309,
  height: 0.823221300742034}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [0, 6]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 5]
- [3, 7]
- [3, 8]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
- [5, 8]
- [7, 8]
