id: syn-4620
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:4065
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 4065
nodes:
- {id: 0, label: ARM_B, length: 0.17586833952495426, volume: 0.0854732756046581, height: 0.8202247191011236}
- {id: 1, label: HEAD, length: 0.10962098858665087, volume: 0.1285458345774858, height: 0.7850512945774304}
- {id: 2, label: BODY, length: 0.013687200695356611, volume: 0.016870707673932516,
  height: 0.6504369538077404}
- {id: 3, label: LOWBODY, length: 0.06566722421446083, volume: 0.16840848014332635,
  height: 0.5454119850187266}
- {id: 4, label: ARM_A, length: 0.15220475554009463, volume: 0.10406091370558375,
  height: 0.7556803995006243}
- {id: 5, label: LEG_B, length: 0.21683694658877378, volume: 0.24201254105703193,
  height: 0.21598002496878893}
- {id: 6, label: LEG_A, length: 0.21905322916702627, volume: 0.2508957897879964, height: 0.22007816316560813}
- {id: 7, label: UNLABELED, length: 0.03414387418749364, volume: 0.0015676321289937293,
  height: 0.9470304975922953}
- {id: 8, label: UNLABELED, length: 0.012917441495189015, volume: 0.0021648253209913403,
  height: 0.9157303370786516}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 8]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 8]
- [5, 6]
- [7, 8]
