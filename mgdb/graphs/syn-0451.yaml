id: syn-0451
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_l~1-2
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: knee_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.19906159221217432, volume: 0.10972900932918703,
  height: 0.6694542253521126}
- {id: 1, label: BODY, length: 0.07242961513813195, volume: 0.16614837849844513, height: 0.6841046277665995}
- {id: 2, label: HEAD, length: 0.08334353493815243, volume: 0.11406041759218125, height: 0.9004694835680753}
- {id: 3, label: LEG_B, length: 0.2588333898443913, volume: 0.28254109284762324, height: 0.2764849969381506}
- {id: 4, label: ARM_A, length: 0.18304971363856648, volume: 0.09118169702354509,
  height: 0.8502347417840375}
- {id: 5, label: LEG_A, length: 0.20328215422858373, volume: 0.23633940470901824,
  height: 0.4507042253521127}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
