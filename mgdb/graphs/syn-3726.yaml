id: syn-3726
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_r+hands_on_hips+arms_forward
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_r
  left_arm_pose: hands_on_hips
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: UNLABELED, length: 0.04392558364213988, volume: 0.001714950695167514,
  height: 0.8284566838783706}
- {id: 1, label: ARM_B, length: 0.16364528397281464, volume: 0.10651068781772526,
  height: 0.8393574297188755}
- {id: 2, label: LEG_B, length: 0.2052776051926168, volume: 0.2324983156734244, height: 0.4576400841461082}
- {id: 3, label: LOWBODY, length: 0.06229166017510106, volume: 0.12555889018190727,
  height: 0.6746987951807228}
- {id: 4, label: BODY, length: 0.015835272305342877, volume: 0.016965762234335765,
  height: 0.783132530120482}
- {id: 5, label: LOWBODY, length: 0.015950437216473462, volume: 0.018435719973050775,
  height: 0.5662650602409638}
- {id: 6, label: HEAD, length: 0.08267668854940911, volume: 0.1275800820726404, height: 0.9031419796834397}
- {id: 7, label: LEG_A, length: 0.22909938183464545, volume: 0.2130213756354505, height: 0.2546512580935989}
- {id: 8, label: ARM_A, length: 0.1812980871114567, volume: 0.15771421571629818, height: 0.7294633077765609}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 6]
- [4, 8]
- [5, 7]
- [5, 8]
- [6, 8]
- [7, 8]
