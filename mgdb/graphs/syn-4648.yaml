id: syn-4648
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2265
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2265
nodes:
- {id: 0, label: UNLABELED, length: 0.025806074815396818, volume: 0.0005901010548056354,
  height: 0.9302325581395346}
- {id: 1, label: ARM_B, length: 0.18605005055297333, volume: 0.09906321457549605,
  height: 0.7784053156146179}
- {id: 2, label: LEG_B, length: 0.18211011981040498, volume: 0.16227779007154977,
  height: 0.2029500430663221}
- {id: 3, label: LEG_A, length: 0.20138755112210235, volume: 0.16537582060927933,
  height: 0.21327767839395745}
- {id: 4, label: BODY_LEGS, length: 0.13648797627266646, volume: 0.35236409235081506,
  height: 0.5074289405684754}
- {id: 5, label: UNLABELED, length: 0.012903037407698428, volume: 0.008187652135428191,
  height: 0.6511627906976744}
- {id: 6, label: HEAD, length: 0.0692190822217407, volume: 0.11381574094563694, height: 0.75}
- {id: 7, label: ARM_A, length: 0.18603610779701696, volume: 0.098325588256989, height: 0.8158390949088624}
edges:
- [0, 1]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
