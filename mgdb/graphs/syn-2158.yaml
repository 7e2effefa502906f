id: syn-2158
topology: HEAD_BODY_ARMS+LEG*2+LOWARM*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_on_body~1-1
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_on_body
  seed: 1
  index: 1
  pose: arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: LOWARM_B, length: 0.1197972178944382, volume: 0.09624624624624624,
  height: 0.5939112487100103}
- {id: 1, label: LEG_B, length: 0.30467252027807645, volume: 0.20975975975975977,
  height: 0.2829944178628389}
- {id: 2, label: HEAD_BODY_ARMS, length: 0.21982250434613596, volume: 0.4316066066066066,
  height: 0.8089181286549708}
- {id: 3, label: LOWARM_A, length: 0.02241218857221314, volume: 0.01981981981981982,
  height: 0.5906432748538012}
- {id: 4, label: LEG_A, length: 0.33329556890913625, volume: 0.24256756756756756,
  height: 0.2792086599477417}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [3, 4]
