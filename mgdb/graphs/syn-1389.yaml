id: syn-1389
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: full~1-2
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: full
  seed: 1
  index: 2
  pose: full
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.22282416949652448, volume: 0.08686168847831666,
  height: 0.7010510510510509}
- {id: 1, label: LEG_B, length: 0.23546363347153557, volume: 0.11098280728765718,
  height: 0.1857445680975093}
- {id: 2, label: LEG_A, length: 0.23514179112061395, volume: 0.10046189376443419,
  height: 0.18932167461579227}
- {id: 3, label: BODY_LEGS, length: 0.2134399860200224, volume: 0.5748011290736464,
  height: 0.6147147147147147}
- {id: 4, label: HEAD_UPARM, length: 0.09313041989130362, volume: 0.1268924813959456,
  height: 0.9115186615186613}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
