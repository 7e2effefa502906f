id: syn-2012
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+kick_r+lunge_l+hands_on_head
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: kick_r
  left_arm_pose: lunge_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.2519581975005667, volume: 0.2240316053189439,
  height: 0.8955022892539725}
- {id: 1, label: LEG_B, length: 0.22934571411970459, volume: 0.2396415494314897, height: 0.3903958207755675}
- {id: 2, label: BODY, length: 0.0823308625316437, volume: 0.1912699942185392, height: 0.6648206751054851}
- {id: 3, label: LEG_A, length: 0.24535055560650554, volume: 0.24869917132395453,
  height: 0.2509704641350211}
- {id: 4, label: ARM_A, length: 0.1910146702415795, volume: 0.09635767970707267, height: 0.8568917018284107}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
