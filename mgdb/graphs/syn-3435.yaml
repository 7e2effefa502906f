id: syn-3435
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.1634146518831621, volume: 0.11485171864866457, height: 0.6711111111111111}
- {id: 1, label: BODY, length: 0.07421570661157509, volume: 0.15629974647721243, height: 0.633611111111111}
- {id: 2, label: HEAD, length: 0.09443914291948499, volume: 0.14073462649607923, height: 0.8792982456140349}
- {id: 3, label: LEG_B, length: 0.2628920455054176, volume: 0.2650197511939154, height: 0.26241545893719803}
- {id: 4, label: ARM_A, length: 0.16759783669889006, volume: 0.10718707623371264,
  height: 0.6318279569892473}
- {id: 5, label: LEG_A, length: 0.23744061638147015, volume: 0.21590708095041566,
  height: 0.26618357487922717}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
