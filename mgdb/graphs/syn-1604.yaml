id: syn-1604
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: squat+lunge_l+squat+hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: lunge_l
  left_arm_pose: squat
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.19275024312022576, volume: 0.1597250303275374, height: 0.7347719620446891}
- {id: 1, label: BODY, length: 0.05967550715755778, volume: 0.1392370939479714, height: 0.6671258034894396}
- {id: 2, label: LOWBODY, length: 0.02629271982729819, volume: 0.038010513546300036,
  height: 0.5614478114478114}
- {id: 3, label: HEAD, length: 0.08199675195355319, volume: 0.12265804016713841, height: 0.8854166666666666}
- {id: 4, label: ARM_A, length: 0.1709227019029435, volume: 0.09826122118883947, height: 0.8461891643709823}
- {id: 5, label: LEG_B, length: 0.25216959818646606, volume: 0.24248551017657363,
  height: 0.28919631093544135}
- {id: 6, label: LEG_A, length: 0.21619247785195544, volume: 0.19962259064563956,
  height: 0.29120473022912047}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [5, 6]
