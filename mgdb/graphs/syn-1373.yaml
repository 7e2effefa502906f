id: syn-1373
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_head~1-2
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_head
  seed: 1
  index: 2
  pose: hands_on_head
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.23173286096659143, volume: 0.21880920162381598,
  height: 0.26274944567627484}
- {id: 1, label: BODY, length: 0.09726467998949706, volume: 0.24059539918809203, height: 0.6347881899871631}
- {id: 2, label: LEG_A, length: 0.24542651496465803, volume: 0.2449255751014885, height: 0.2730646871686108}
- {id: 3, label: ARM_B, length: 0.1465079007282501, volume: 0.09404600811907984, height: 0.8986866791744839}
- {id: 4, label: HEAD, length: 0.07418516559796783, volume: 0.11217861975642761, height: 0.8466898954703833}
- {id: 5, label: ARM_A, length: 0.15438126193398677, volume: 0.08728010825439783,
  height: 0.7799161585365854}
- {id: 6, label: UNLABELED, length: 0.030359045310981807, volume: 0.0013531799729364006,
  height: 0.9121951219512194}
- {id: 7, label: UNLABELED, length: 0.02014257050806698, volume: 0.0008119079837618404,
  height: 0.888719512195122}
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
