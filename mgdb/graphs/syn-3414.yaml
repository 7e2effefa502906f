id: syn-3414
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.16578125772782454, volume: 0.11406043096183942,
  height: 0.628421052631579}
- {id: 1, label: LEG_B, length: 0.23130868187522838, volume: 0.23949680991934513,
  height: 0.23752860411899318}
- {id: 2, label: BODY, length: 0.07654641670838426, volume: 0.1796677500902853, height: 0.5578947368421052}
- {id: 3, label: UNLABELED, length: 0.013552443854346384, volume: 0.006801492716985675,
  height: 0.6538011695906433}
- {id: 4, label: HEAD, length: 0.08903762594340492, volume: 0.12357048272541228, height: 0.7627680311890839}
- {id: 5, label: LEG_A, length: 0.2491924703533662, volume: 0.2382328156976044, height: 0.21362229102167177}
- {id: 6, label: ARM_A, length: 0.1745811035374454, volume: 0.09817021788852774, height: 0.8316852737905368}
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
