id: syn-3225
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+t_pose+lunge_l+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: t_pose
  left_arm_pose: lunge_l
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.15594294321881733, volume: 0.09155676822798244,
  height: 0.8242381289865344}
- {id: 1, label: BODY, length: 0.05327742945855317, volume: 0.032969531605275125,
  height: 0.7640562248995985}
- {id: 2, label: LEG_B, length: 0.22516841268304022, volume: 0.24996210398666063,
  height: 0.2673334848829279}
- {id: 3, label: LOWBODY, length: 0.06740297021770623, volume: 0.1700773078672124,
  height: 0.6626506024096385}
- {id: 4, label: UNLABELED, length: 0.014897828821873002, volume: 0.002273760800363802,
  height: 0.7751004016064259}
- {id: 5, label: HEAD, length: 0.0756517751797634, volume: 0.11899348188570563, height: 0.9082998661311914}
- {id: 6, label: LEG_A, length: 0.22516841268304022, volume: 0.24056389267849027,
  height: 0.26710616049102065}
- {id: 7, label: ARM_A, length: 0.18249022773720636, volume: 0.09360315294830984,
  height: 0.8756024096385543}
edges:
- [0, 4]
- [0, 5]
- [0, 7]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]
