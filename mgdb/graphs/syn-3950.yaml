id: syn-3950
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3390
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3390
nodes:
- {id: 0, label: LEG_B, length: 0.2838622402952533, volume: 0.25386580610461207, height: 0.2522222222222223}
- {id: 1, label: BODY_ARM, length: 0.1167562441220026, volume: 0.2626058894715611,
  height: 0.6604938271604938}
- {id: 2, label: LEG_A, length: 0.2885226104421256, volume: 0.2318139034556945, height: 0.2615151515151515}
- {id: 3, label: HEAD_UPARM, length: 0.10167453116275736, volume: 0.16027968266774237,
  height: 0.8930718954248366}
- {id: 4, label: ARM_A, length: 0.2091843739778613, volume: 0.09143471830038995, height: 0.6803174603174603}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
