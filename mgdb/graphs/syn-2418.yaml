id: syn-2418
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+kick_r+knee_raised_r+hands_on_head
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: kick_r
  left_arm_pose: knee_raised_r
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.2661598995037071, volume: 0.23648904722201167,
  height: 0.9033841384655126}
- {id: 1, label: BODY, length: 0.011973615541266596, volume: 0.01478056545137573,
  height: 0.7594936708860759}
- {id: 2, label: LEG_B, length: 0.24225438256400045, volume: 0.244902599863564, height: 0.39853325296363273}
- {id: 3, label: LOWBODY, length: 0.06977597803054517, volume: 0.16357159099522472,
  height: 0.6576652601969057}
- {id: 4, label: ARM_A, length: 0.17820093887880914, volume: 0.10263018267262942,
  height: 0.8051400076716532}
- {id: 5, label: LEG_A, length: 0.23163518548167156, volume: 0.23762601379519444,
  height: 0.2667205314660202}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
