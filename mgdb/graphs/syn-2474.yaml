id: syn-2474
topology: ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+kick_r+arm_on_body_l+hands_on_head
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: kick_r
  left_arm_pose: arm_on_body_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.33188641777491096, volume: 0.31234179642555804,
  height: 0.8977413750310249}
- {id: 1, label: LEG_B, length: 0.29263229256529544, volume: 0.2492137761755005, height: 0.39853325296363273}
- {id: 2, label: ARM_A, length: 0.09605293057336817, volume: 0.19851192759070338,
  height: 0.6640295358649789}
- {id: 3, label: LEG_A, length: 0.2794283590864255, volume: 0.2399324998082381, height: 0.2667205314660202}
edges:
- [0, 2]
- [1, 2]
- [1, 3]
- [2, 3]
