id: syn-2036
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_r+upper_arm_on_body_l+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.20758079128253615, volume: 0.11284234975321786,
  height: 0.8324618736383443}
- {id: 1, label: LEG_B, length: 0.24875733470978942, volume: 0.23884641440046459,
  height: 0.4143222506393862}
- {id: 2, label: LOWBODY, length: 0.07004507150831982, volume: 0.1372302332333301,
  height: 0.6058823529411765}
- {id: 3, label: HEAD_UPARM, length: 0.0833455614263269, volume: 0.16006967966708607,
  height: 0.817156862745098}
- {id: 4, label: BODY, length: 0.021500290238251882, volume: 0.02264589180296139,
  height: 0.7009803921568628}
- {id: 5, label: LEG_A, length: 0.28107310527052026, volume: 0.25471789412561696,
  height: 0.23898500576701268}
- {id: 6, label: ARM_A, length: 0.08769784556425558, volume: 0.07364753701732316,
  height: 0.6536764705882353}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [4, 6]
