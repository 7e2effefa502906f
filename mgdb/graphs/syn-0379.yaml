id: syn-0379
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_r+hands_on_hips+arms_forward
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_r
  left_arm_pose: hands_on_hips
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: LEG_B, length: 0.23235241473607618, volume: 0.24263431542461003,
  height: 0.44694498804087845}
- {id: 1, label: ARM_B, length: 0.16520175823963573, volume: 0.09768394517094689,
  height: 0.8426866990720284}
- {id: 2, label: BODY, length: 0.07349702263275058, volume: 0.1804001890657003, height: 0.6852359208523591}
- {id: 3, label: HEAD, length: 0.08059256645299036, volume: 0.10950055144162595, height: 0.9031963470319636}
- {id: 4, label: LOWBODY, length: 0.019189145484459356, volume: 0.019064124783362214,
  height: 0.5616438356164384}
- {id: 5, label: ARM_A, length: 0.19282032134539417, volume: 0.15204033401607056,
  height: 0.7289733392252172}
- {id: 6, label: LEG_A, length: 0.2363467711086937, volume: 0.1986765400976839, height: 0.24869916109164278}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
