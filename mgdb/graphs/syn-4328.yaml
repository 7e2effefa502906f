id: syn-4328
topology: ARM*2+BODY_LEGS+HEAD_BODY_UPARMS+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:600
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 600
nodes:
- {id: 0, label: ARM_B, length: 0.14696463651989114, volume: 0.07239141288067898,
  height: 0.6384868421052631}
- {id: 1, label: HEAD_BODY_UPARMS, length: 0.128582651622418, volume: 0.21255616575137293,
  height: 0.8877923976608184}
- {id: 2, label: LEG_A, length: 0.15319531282901164, volume: 0.05329505741387918,
  height: 0.04233409610983983}
- {id: 3, label: LEG_B, length: 0.08482108670213825, volume: 0.03619570644033949,
  height: 0.1776315789473684}
- {id: 4, label: BODY_LEGS, length: 0.2351280970209815, volume: 0.5047428856714927,
  height: 0.5067434210526315}
- {id: 5, label: UNLABELED, length: 0.03624744969940689, volume: 0.0017473789316025958,
  height: 0.11184210526315788}
- {id: 6, label: ARM_A, length: 0.13795522381289588, volume: 0.08774338492261606,
  height: 0.6970394736842107}
- {id: 7, label: LEG_A, length: 0.07710554179325678, volume: 0.03132800798801797,
  height: 0.17763157894736842}
edges:
- [0, 1]
- [0, 4]
- [0, 6]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 6]
- [4, 7]
- [5, 7]
