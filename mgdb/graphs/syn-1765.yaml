id: syn-1765
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: hands_clasped~1-0
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_clasped
  seed: 1
  index: 0
  pose: hands_clasped
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.14446377230953575, volume: 0.094604514589833, height: 0.8236842105263159}
- {id: 1, label: BODY, length: 0.07645070507557852, volume: 0.1835199119104423, height: 0.6644736842105263}
- {id: 2, label: UNLABELED, length: 0.013584324283387487, volume: 0.007157276564507249,
  height: 0.7763157894736842}
- {id: 3, label: LEG_B, length: 0.2395425107042725, volume: 0.2365571664525601, height: 0.28403890160183054}
- {id: 4, label: HEAD_UPARM, length: 0.09012647517598578, volume: 0.16076344283354746,
  height: 0.894736842105263}
- {id: 5, label: LEG_A, length: 0.24808627330340882, volume: 0.21848045512938152,
  height: 0.25483351235230933}
- {id: 6, label: ARM_A, length: 0.13678474452811706, volume: 0.09478803450174343,
  height: 0.8466819221967963}
- {id: 7, label: UNLABELED, length: 0.05096119461971407, volume: 0.004129198017984952,
  height: 0.9039473684210525}
edges:
- [0, 1]
- [0, 2]
- [0, 6]
- [0, 7]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]
- [6, 7]
