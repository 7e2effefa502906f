id: syn-2678
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.1778526169959631, volume: 0.08191090757701915, height: 0.654054054054054}
- {id: 1, label: BODY, length: 0.08116780648860272, volume: 0.20358034970857616, height: 0.6489136195018547}
- {id: 2, label: UNLABELED, length: 0.0155471106143114, volume: 0.009679433805162363,
  height: 0.7807807807807807}
- {id: 3, label: HEAD, length: 0.07379156739227832, volume: 0.10782681099084097, height: 0.8986486486486486}
- {id: 4, label: LEG_B, length: 0.2578686619140328, volume: 0.2566611157368859, height: 0.2652761457109283}
- {id: 5, label: ARM_A, length: 0.1600158678585019, volume: 0.10574521232306411, height: 0.6825933075933075}
- {id: 6, label: LEG_A, length: 0.2337563687363097, volume: 0.23459616985845128, height: 0.282921219091432}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 5]
- [4, 6]
