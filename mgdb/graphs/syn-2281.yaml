id: syn-2281
topology: ARM*2+BODY_LEGS+HEAD_BODY_UPARMS/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+legs_together
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.13806688230971553, volume: 0.09122358426712793,
  height: 0.7040816326530613}
- {id: 1, label: BODY_LEGS, length: 0.5004244196009838, volume: 0.5648642550951343,
  height: 0.32709663218137797}
- {id: 2, label: HEAD_BODY_UPARMS, length: 0.20769439082489952, volume: 0.2499811987666391,
  height: 0.8630460448642265}
- {id: 3, label: ARM_A, length: 0.1538143072644011, volume: 0.09393096187109874, height: 0.7053571428571428}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
