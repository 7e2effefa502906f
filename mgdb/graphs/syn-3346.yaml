id: syn-3346
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: squat~1-0
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: squat
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.01841254365871041, volume: 0.0011546677443565615,
  height: 0.6929824561403509}
- {id: 1, label: ARM_B, length: 0.14896488526542212, volume: 0.09901275907857514,
  height: 0.7862667421241276}
- {id: 2, label: UNLABELED, length: 0.018412543658710402, volume: 0.0006928006466139368,
  height: 0.706140350877193}
- {id: 3, label: HEAD, length: 0.07934918288620343, volume: 0.12678251833035045, height: 0.9138401559454191}
- {id: 4, label: LEG_B, length: 0.25574140260038214, volume: 0.2620518445817216, height: 0.2983700385716064}
- {id: 5, label: UNLABELED, length: 0.013322790975332075, volume: 0.008544541308238554,
  height: 0.7738791423001949}
- {id: 6, label: BODY, length: 0.053353018450183996, volume: 0.11431210669129958,
  height: 0.6656034024455076}
- {id: 7, label: ARM_A, length: 0.17851784997436454, volume: 0.11789157669880493,
  height: 0.8887061403508774}
- {id: 8, label: LEG_A, length: 0.23392578253069093, volume: 0.2695571849200392, height: 0.29479000531632105}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 5]
- [4, 6]
- [4, 8]
- [5, 6]
- [5, 7]
- [6, 7]
- [6, 8]
