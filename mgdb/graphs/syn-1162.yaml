id: syn-1162
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+squat+knee_raised_l+upper_arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: squat
  left_arm_pose: knee_raised_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.0986130841098699, volume: 0.10648877102842463, height: 0.6323586744639375}
- {id: 1, label: LEG_B, length: 0.270341508536242, volume: 0.2802685008701417, height: 0.24719456298403675}
- {id: 2, label: LOWBODY, length: 0.05056393334885303, volume: 0.07458357503936357,
  height: 0.5789473684210527}
- {id: 3, label: BODY, length: 0.035599855194880896, volume: 0.049556642081710456,
  height: 0.7017543859649122}
- {id: 4, label: HEAD_UPARM, length: 0.10220688116561151, volume: 0.14452639429850006,
  height: 0.8764132553606239}
- {id: 5, label: LEG_A, length: 0.2616968082873846, volume: 0.25532443855142123, height: 0.23992852501624437}
- {id: 6, label: ARM_A, length: 0.18097792935715812, volume: 0.0892516781304384, height: 0.7005847953216373}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
