id: syn-0067
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: lunge_l~1-2
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: lunge_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1674042595196355, volume: 0.09155498143064751, height: 0.7658730158730161}
- {id: 1, label: LOWBODY, length: 0.0807764374553413, volume: 0.2060390763765542,
  height: 0.6659611992945327}
- {id: 2, label: BODY, length: 0.02432906638415835, volume: 0.03536250605522364, height: 0.8095238095238095}
- {id: 3, label: LEG_B, length: 0.24835490106198016, volume: 0.23720329404165996,
  height: 0.27165135059871903}
- {id: 4, label: HEAD, length: 0.06768360694904217, volume: 0.10382690134022285, height: 0.9206349206349206}
- {id: 5, label: ARM_A, length: 0.16490158542083236, volume: 0.07298562893589537,
  height: 0.951814058956916}
- {id: 6, label: LEG_A, length: 0.24655014320901014, volume: 0.25302761181979655,
  height: 0.30925925925925923}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 6]
- [2, 4]
- [2, 5]
- [3, 6]
- [4, 5]
