id: syn-3088
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.19168119479911758, volume: 0.10206413283570721,
  height: 0.7486397201710067}
- {id: 1, label: BODY, length: 0.08683814166441009, volume: 0.14669814913550158, height: 0.6811621485943776}
- {id: 2, label: LEG_B, length: 0.24277818242277985, volume: 0.23878437047756876,
  height: 0.46865723764623707}
- {id: 3, label: HEAD_UPARM, length: 0.09021588020501206, volume: 0.16482595780333614,
  height: 0.8970883534136547}
- {id: 4, label: ARM_A, length: 0.1169065712342041, volume: 0.09566608271764795, height: 0.7260542168674697}
- {id: 5, label: LEG_A, length: 0.27158002967447636, volume: 0.2519613070302384, height: 0.26786390846404484}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
