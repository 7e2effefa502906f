id: syn-2906
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+knee_raised_l+hands_on_head+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: knee_raised_l
  left_arm_pose: hands_on_head
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: LEG_B, length: 0.25107197115657254, volume: 0.25895168248490075,
  height: 0.26111727709951904}
- {id: 1, label: LOWBODY, length: 0.06942242511294423, volume: 0.1716997411561691,
  height: 0.6642156862745098}
- {id: 2, label: ARM_A, length: 0.20086469631364867, volume: 0.09954702329594477,
  height: 0.8516499282639886}
- {id: 3, label: BODY, length: 0.01633625270116083, volume: 0.01952113891285591, height: 0.7705882352941177}
- {id: 4, label: LEG_A, length: 0.21892144486066406, volume: 0.24816652286453839,
  height: 0.44263662911973284}
- {id: 5, label: HEAD_UPARM, length: 0.2433832098550096, volume: 0.20211389128559099,
  height: 0.8983529411764706}
edges:
- [0, 1]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [3, 5]
