id: syn-4400
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1620
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1620
nodes:
- {id: 0, label: BODY_LEGS, length: 0.13628500619859502, volume: 0.3644931227712684,
  height: 0.5897435897435898}
- {id: 1, label: LEG_B, length: 0.22121919553453073, volume: 0.15919510952623533,
  height: 0.20499419279907088}
- {id: 2, label: ARM_B, length: 0.16884759426868937, volume: 0.10354049923586345,
  height: 0.8669950738916256}
- {id: 3, label: LEG_A, length: 0.21662111041178234, volume: 0.17180336220071316,
  height: 0.19982993197278912}
- {id: 4, label: HEAD, length: 0.06606444019171916, volume: 0.10545084055017828, height: 0.8324175824175825}
- {id: 5, label: ARM_A, length: 0.1674686262856608, volume: 0.09488028527763624, height: 0.7152777777777777}
- {id: 6, label: UNLABELED, length: 0.023494027109022438, volume: 0.0006367804381049413,
  height: 0.6716269841269842}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [5, 6]
