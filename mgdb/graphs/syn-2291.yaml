id: syn-2291
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_C, length: 0.26892247634786515, volume: 0.20191958118228748,
  height: 0.7867132867132867}
- {id: 1, label: LEG_B, length: 0.2559909442084651, volume: 0.23304006398603938, height: 0.40364265364265367}
- {id: 2, label: BODY, length: 0.03945548451472648, volume: 0.036719261252090456,
  height: 0.7387820512820512}
- {id: 3, label: HEAD, length: 0.07937929042944536, volume: 0.15363920599142003, height: 0.9030448717948717}
- {id: 4, label: LOWBODY, length: 0.0572728829482496, volume: 0.056496764342325305,
  height: 0.6923076923076923}
- {id: 5, label: LOWBODY, length: 0.054209315256548235, volume: 0.09023485784919653,
  height: 0.6337606837606837}
- {id: 6, label: LEG_A, length: 0.24476960629470015, volume: 0.22795026539664073,
  height: 0.2701400254591743}
edges:
- [0, 2]
- [0, 3]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [5, 6]
