id: syn-4021
topology: ARM*2+BODY+BODY_LEGS+HEAD+LOWARM/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:900
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 900
nodes:
- {id: 0, label: BODY_LEGS, length: 0.3148309481647833, volume: 0.1655793319415449,
  height: 0.18039215686274512}
- {id: 1, label: BODY_LEGS, length: 0.20529298644777694, volume: 0.5238778705636743,
  height: 0.7249134948096885}
- {id: 2, label: ARM_B, length: 0.10579944589810267, volume: 0.08663883089770355,
  height: 0.8794480755265068}
- {id: 3, label: BODY, length: 0.016167722781718154, volume: 0.012134655532359082,
  height: 0.9193899782135075}
- {id: 4, label: UNLABELED, length: 0.02019167875919562, volume: 0.0024791231732776624,
  height: 0.7369281045751633}
- {id: 5, label: LOWARM_A, length: 0.07447771117419971, volume: 0.012656576200417538,
  height: 0.6345315904139432}
- {id: 6, label: HEAD, length: 0.08080213445321821, volume: 0.1050365344467641, height: 0.9393090569561158}
- {id: 7, label: ARM_A, length: 0.15397549357077867, volume: 0.09068371607515657,
  height: 0.7309368191721134}
- {id: 8, label: UNLABELED, length: 0.028461878750226884, volume: 0.0009133611691022964,
  height: 0.5333333333333332}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 6]
- [3, 7]
- [4, 5]
- [5, 8]
- [6, 7]
