id: syn-3315
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: t_pose~1-2
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: t_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1746705359358135, volume: 0.09687069945551367, height: 0.9147927689594355}
- {id: 1, label: LEG_B, length: 0.2113174206253536, volume: 0.22886375875067314, height: 0.25727513227513227}
- {id: 2, label: LOWBODY, length: 0.0816646815451545, volume: 0.21611918865553761,
  height: 0.648589065255732}
- {id: 3, label: BODY, length: 0.015246252163652538, volume: 0.011428229521929038,
  height: 0.7724867724867723}
- {id: 4, label: HEAD, length: 0.07115968692136204, volume: 0.12391551486866512, height: 0.8864087301587302}
- {id: 5, label: LEG_A, length: 0.21474429908215711, volume: 0.2184527014898582, height: 0.2679434092477571}
- {id: 6, label: ARM_A, length: 0.16119408537074975, volume: 0.10058038652545923,
  height: 0.7800536881419234}
- {id: 7, label: UNLABELED, length: 0.01825679150246743, volume: 0.0008975049362771495,
  height: 0.7011904761904761}
- {id: 8, label: UNLABELED, length: 0.01918393685522235, volume: 0.0005385029617662897,
  height: 0.6979166666666666}
- {id: 9, label: UNLABELED, length: 0.032562309998067106, volume: 0.002333512834320589,
  height: 0.7083333333333334}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
- [6, 7]
- [6, 8]
- [6, 9]
- [7, 8]
- [7, 9]
- [8, 9]
