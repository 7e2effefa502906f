id: syn-4118
topology: ARM*2+BODY+HEAD_UPARM+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:1080
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 1080
nodes:
- {id: 0, label: LOWARM_A, length: 0.05122183957841154, volume: 0.010570824524312896,
  height: 0.547945205479452}
- {id: 1, label: ARM_B, length: 0.07811817135490907, volume: 0.0827011565725656, height: 0.7035225048923679}
- {id: 2, label: LOWBODY, length: 0.05034200977294394, volume: 0.06230568337271483,
  height: 0.5881278538812785}
- {id: 3, label: UNLABELED, length: 0.01242850235081954, volume: 0.007586121129212785,
  height: 0.7534246575342465}
- {id: 4, label: HEAD_UPARM, length: 0.08744114968915585, volume: 0.1575674667329934,
  height: 0.8835616438356165}
- {id: 5, label: LEG_B, length: 0.21388311989476141, volume: 0.2024623803009576, height: 0.27410624791179417}
- {id: 6, label: ARM_A, length: 0.12494587178719191, volume: 0.11826887203084194,
  height: 0.6146515783204288}
- {id: 7, label: BODY, length: 0.07473442925089811, volume: 0.10807113543091657, height: 0.6500978473581213}
- {id: 8, label: LOWBODY, length: 0.0567135435952635, volume: 0.04141275960701406,
  height: 0.49375951293759507}
- {id: 9, label: LEG_A, length: 0.2501713627256453, volume: 0.20905360029847034, height: 0.2675591531755914}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 7]
- [2, 8]
- [2, 9]
- [3, 4]
- [3, 6]
- [3, 7]
- [5, 7]
- [5, 8]
- [5, 9]
- [6, 7]
- [7, 8]
- [7, 9]
- [8, 9]
