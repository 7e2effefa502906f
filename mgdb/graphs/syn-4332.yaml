id: syn-4332
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:720
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 720
nodes:
- {id: 0, label: ARM_B, length: 0.10798062485598608, volume: 0.06947666924465068,
  height: 0.7240259740259739}
- {id: 1, label: BODY_LEGS, length: 0.22383227360844787, volume: 0.48543439030678015,
  height: 0.5259740259740259}
- {id: 2, label: BODY, length: 0.027652597221893272, volume: 0.03248259860788864,
  height: 0.7792207792207791}
- {id: 3, label: HEAD_UPARM, length: 0.10352920923456983, volume: 0.16447538025264244,
  height: 0.9025974025974025}
- {id: 4, label: ARM_A, length: 0.1606560552681857, volume: 0.09010054137664346, height: 0.7210615471485037}
- {id: 5, label: BODY_LEGS, length: 0.37634923981091717, volume: 0.1580304202113947,
  height: 0.13443963443963447}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
