id: syn-2342
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+lunge_l+arms_raised+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: lunge_l
  left_arm_pose: arms_raised
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.18522722606679906, volume: 0.12011173184357543,
  height: 0.6016195406876409}
- {id: 1, label: LEG_B, length: 0.21935754157785003, volume: 0.2338064321304545, height: 0.22873799725651578}
- {id: 2, label: LOWBODY, length: 0.0818940873322478, volume: 0.1824701796768836,
  height: 0.5128600823045267}
- {id: 3, label: BODY, length: 0.018574583399996205, volume: 0.01743922693643364,
  height: 0.6310013717421125}
- {id: 4, label: LEG_A, length: 0.22953846378801018, volume: 0.23033368564094822,
  height: 0.22310405643738976}
- {id: 5, label: HEAD, length: 0.0824025983698507, volume: 0.12615129095576025, height: 0.746656378600823}
- {id: 6, label: ARM_A, length: 0.18300549946524589, volume: 0.08968745281594445,
  height: 0.8377804327625117}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
