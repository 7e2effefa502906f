id: syn-4525
topology: ARM+BODY_LEGS+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 02_01:15
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 02_01.bvh
  frame: 15
nodes:
- {id: 0, label: ARM_A, length: 0.15368376718474494, volume: 0.10423097875431268,
  height: 0.6843607305936072}
- {id: 1, label: HEAD_BODY_UPARMS, length: 0.12625945283032497, volume: 0.21418195024514253,
  height: 0.889873757722267}
- {id: 2, label: BODY_LEGS, length: 0.20092915529935804, volume: 0.3782458688941347,
  height: 0.6025570776255708}
- {id: 3, label: LEG_B, length: 0.24883733953905, volume: 0.14481568912293444, height: 0.2321156773211568}
- {id: 4, label: LEG_A, length: 0.2702902851465221, volume: 0.15852551298347556, height: 0.1946510110893673}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
