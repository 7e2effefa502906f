id: syn-0738
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: squat+kick_r+squat+hands_on_head
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: kick_r
  left_arm_pose: squat
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: ARM_B, length: 0.12593094760777993, volume: 0.1086761069903349, height: 0.8671296296296296}
- {id: 1, label: HEAD, length: 0.05738619631545889, volume: 0.01640818161384581, height: 0.9722222222222225}
- {id: 2, label: LOWARM_A, length: 0.047945108624357934, volume: 0.020229265003371546,
  height: 0.9972222222222223}
- {id: 3, label: HEAD, length: 0.08252755097993202, volume: 0.10485502360080917, height: 0.8807870370370369}
- {id: 4, label: BODY, length: 0.07510694645018144, volume: 0.17734322319622386, height: 0.6545584045584045}
- {id: 5, label: LEG_B, length: 0.21293295188056588, volume: 0.24556080017981569,
  height: 0.41702279202279213}
- {id: 6, label: LEG_A, length: 0.22833067653455813, volume: 0.2310631602607328, height: 0.25996376811594196}
- {id: 7, label: ARM_A, length: 0.16983962160716579, volume: 0.09586423915486626,
  height: 0.8348765432098765}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 7]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 6]
