id: syn-0272
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_l+walk_l+arms_raised
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_l
  left_arm_pose: walk_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.18576114042398403, volume: 0.09906630796012027,
  height: 0.8504464285714286}
- {id: 1, label: LEG_B, length: 0.25348340953532617, volume: 0.26380756448805187,
  height: 0.23378191856452712}
- {id: 2, label: BODY, length: 0.07287220517099674, volume: 0.19085298306694096, height: 0.5955026455026454}
- {id: 3, label: HEAD, length: 0.07899095655585278, volume: 0.11235955056179775, height: 0.784920634920635}
- {id: 4, label: LEG_A, length: 0.22968958308713167, volume: 0.23832884950150338,
  height: 0.3881330309901739}
- {id: 5, label: ARM_A, length: 0.17920270522670856, volume: 0.0955847444215857, height: 0.5922619047619048}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
