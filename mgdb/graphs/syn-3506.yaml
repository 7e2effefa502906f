id: syn-3506
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_A, length: 0.18731042760480357, volume: 0.1251415966136052, height: 0.8061002178649237}
- {id: 1, label: LEG_B, length: 0.24148852992694525, volume: 0.23895546413879445,
  height: 0.407694516221648}
- {id: 2, label: BODY, length: 0.08056848279771302, volume: 0.1740893102009181, height: 0.6851851851851851}
- {id: 3, label: HEAD_UPARM, length: 0.23862407724414272, volume: 0.22160615274548381,
  height: 0.9388203017832648}
- {id: 4, label: LEG_A, length: 0.2520084824263955, volume: 0.24020747630119835, height: 0.2730573710965868}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
