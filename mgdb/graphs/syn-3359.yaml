id: syn-3359
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_l~1-1
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 1
  pose: arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.17859859727990055, volume: 0.09236031927023945,
  height: 0.6773761713520751}
- {id: 1, label: HEAD_UPARM, length: 0.09154840446581082, volume: 0.1700114025085519,
  height: 0.8971441320838912}
- {id: 2, label: LEG_B, length: 0.2488152819100637, volume: 0.2346066134549601, height: 0.2797070635483109}
- {id: 3, label: BODY, length: 0.07849179242500348, volume: 0.16009122006841506, height: 0.6987951807228917}
- {id: 4, label: LEG_A, length: 0.26719376324220634, volume: 0.22035347776510833,
  height: 0.2944578313253012}
- {id: 5, label: LOWBODY, length: 0.019065087790841685, volume: 0.011687571265678449,
  height: 0.5923694779116466}
- {id: 6, label: ARM_A, length: 0.11628707288617347, volume: 0.11088939566704675,
  height: 0.6178714859437752}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [3, 6]
- [4, 5]
- [5, 6]
