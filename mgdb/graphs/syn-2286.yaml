id: syn-2286
topology: ARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_A, length: 0.22911792416094467, volume: 0.12044947279304241,
  height: 0.7017463235294117}
- {id: 1, label: LOWARM_A, length: 0.10247420034358685, volume: 0.20272454398522283,
  height: 0.6323529411764706}
- {id: 2, label: LEG_B, length: 0.27382711630656004, volume: 0.24390056184099132,
  height: 0.2790143084260731}
- {id: 3, label: HEAD_UPARM, length: 0.11500960384549663, volume: 0.20026167936581238,
  height: 0.8750000000000002}
- {id: 4, label: LEG_A, length: 0.2795711553434118, volume: 0.23266374201493115, height: 0.26040172166427544}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
