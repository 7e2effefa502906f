id: syn-4646
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1905
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1905
nodes:
- {id: 0, label: UNLABELED, length: 0.02996484321887643, volume: 0.0026015320132967193,
  height: 0.9610389610389611}
- {id: 1, label: ARM_B, length: 0.17130471985147044, volume: 0.11128775834658187,
  height: 0.7889237199582027}
- {id: 2, label: UNLABELED, length: 0.02157868741279904, volume: 0.001011706894059835,
  height: 0.9480519480519481}
- {id: 3, label: LEG_B, length: 0.18658276702218624, volume: 0.17907212024859084,
  height: 0.2531811622720713}
- {id: 4, label: BODY_LEGS, length: 0.10780543872161878, volume: 0.2775690128631305,
  height: 0.551948051948052}
- {id: 5, label: HEAD, length: 0.0787368206569836, volume: 0.12675242087006794, height: 0.7783549783549782}
- {id: 6, label: BODY, length: 0.016946122592367215, volume: 0.020306402659343834,
  height: 0.6998556998556996}
- {id: 7, label: ARM_A, length: 0.16894359876257706, volume: 0.09582309582309581,
  height: 0.8231079265562022}
- {id: 8, label: LEG_A, length: 0.2181370017611213, volume: 0.18557595028183263, height: 0.22821622821622822}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 8]
- [4, 6]
- [4, 8]
- [5, 6]
- [5, 7]
- [6, 7]
