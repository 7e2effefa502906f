id: syn-3872
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1020
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1020
nodes:
- {id: 0, label: LEG_B, length: 0.21709484839308568, volume: 0.2334364526939933, height: 0.33923162761039366}
- {id: 1, label: BODY, length: 0.0787346852904454, volume: 0.23704563031709205, height: 0.8227752639517347}
- {id: 2, label: LEG_A, length: 0.2297547923681098, volume: 0.22467130703789637, height: 0.32928727046374107}
- {id: 3, label: ARM_B, length: 0.16014391276381762, volume: 0.0920340293890178, height: 0.7550276520864755}
- {id: 4, label: HEAD, length: 0.09029734917876334, volume: 0.12554782160350605, height: 0.9352532679738563}
- {id: 5, label: ARM_A, length: 0.17984830482685482, volume: 0.08610466615106986,
  height: 0.7453797610998423}
- {id: 6, label: UNLABELED, length: 0.027798038008409198, volume: 0.0009022944057746841,
  height: 0.5171568627450981}
- {id: 7, label: UNLABELED, length: 0.016328069170514062, volume: 0.0002577984016499098,
  height: 0.5326797385620916}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
