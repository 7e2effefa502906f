id: syn-4312
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:390
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 390
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.10421452713176052, volume: 0.14676524953789277,
  height: 0.8898066075745367}
- {id: 1, label: ARM_A, length: 0.12579895228370805, volume: 0.10437461491065925,
  height: 0.6815068493150684}
- {id: 2, label: ARM_B, length: 0.1814263205976975, volume: 0.10104744300677755, height: 0.6329908675799086}
- {id: 3, label: BODY_LEGS, length: 0.1252120277120412, volume: 0.30203327171903877,
  height: 0.6241438356164384}
- {id: 4, label: LEG_A, length: 0.23190081369323826, volume: 0.18348736906962412,
  height: 0.22945205479452052}
- {id: 5, label: LEG_B, length: 0.2314473585815545, volume: 0.1622920517560074, height: 0.2287671232876712}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
