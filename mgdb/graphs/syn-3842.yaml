id: syn-3842
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:30
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 30
nodes:
- {id: 0, label: ARM_A, length: 0.16569396342906773, volume: 0.11070921069629247,
  height: 0.754754754754755}
- {id: 1, label: HEAD_UPARM, length: 0.10538201480114322, volume: 0.18201782715411446,
  height: 0.9130067567567567}
- {id: 2, label: BODY, length: 0.02581126478397738, volume: 0.021573440124014985,
  height: 0.8029279279279279}
- {id: 3, label: BODY_LEGS, length: 0.12547030520453228, volume: 0.2941480428885157,
  height: 0.6287878787878788}
- {id: 4, label: LEG_B, length: 0.2382940558895898, volume: 0.15850665288722388, height: 0.24039829302987192}
- {id: 5, label: ARM_B, length: 0.10093063442071631, volume: 0.07427980881023123,
  height: 0.7000529941706413}
- {id: 6, label: LEG_A, length: 0.23841776147097324, volume: 0.1587650174396073, height: 0.225}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
