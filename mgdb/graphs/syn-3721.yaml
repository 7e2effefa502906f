id: syn-3721
topology: ARM+BODY+HEAD_UPARM+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+lunge_l+hands_on_head+hands_on_hips
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: lunge_l
  left_arm_pose: hands_on_head
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LOWBODY, length: 0.048930279820047565, volume: 0.03872043843450289,
  height: 0.7064935064935064}
- {id: 1, label: ARM_A, length: 0.16558510603297427, volume: 0.13087508190861974,
  height: 0.6719851576994434}
- {id: 2, label: BODY, length: 0.019019658175704224, volume: 0.012509680109608625,
  height: 0.7326839826839826}
- {id: 3, label: LEG_B, length: 0.216598138984336, volume: 0.20557574313456842, height: 0.24409681227863045}
- {id: 4, label: UNLABELED, length: 0.0086954468413694, volume: 0.004527312801572645,
  height: 0.4978354978354978}
- {id: 5, label: LOWBODY, length: 0.06744048939868785, volume: 0.1284327157919819,
  height: 0.6044372294372294}
- {id: 6, label: LOWBODY, length: 0.011885241267153101, volume: 0.0150711860368142,
  height: 0.7258297258297258}
- {id: 7, label: HEAD_UPARM, length: 0.2477018696736614, volume: 0.22654434979448382,
  height: 0.8821178821178822}
- {id: 8, label: LEG_A, length: 0.2141437698060662, volume: 0.23774349198784772, height: 0.26920995670995673}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [4, 5]
- [4, 8]
- [5, 6]
- [5, 8]
- [6, 7]
