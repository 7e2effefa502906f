id: syn-2984
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: lunge_l~1-2
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: lunge_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16384176134428066, volume: 0.09949136868064119,
  height: 0.7591549295774649}
- {id: 1, label: LOWBODY, length: 0.07973876221846275, volume: 0.17555487053020963,
  height: 0.6338028169014085}
- {id: 2, label: BODY, length: 0.024648355211016895, volume: 0.03213625154130703,
  height: 0.7765258215962441}
- {id: 3, label: HEAD, length: 0.06910386980178666, volume: 0.11428791615289766, height: 0.9010473094980137}
- {id: 4, label: LEG_B, length: 0.23703663149023846, volume: 0.24244759556103576,
  height: 0.26358148893360167}
- {id: 5, label: ARM_A, length: 0.18361592890224288, volume: 0.08639025893958077,
  height: 0.9405320813771518}
- {id: 6, label: LEG_A, length: 0.24201469103197165, volume: 0.24969173859432803,
  height: 0.27893447642376}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
