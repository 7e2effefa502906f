id: syn-3005
topology: ARM*2+BODY+HEAD+HEAD_UPARM+LEG*2+LOWARM/c4
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_head~1-0
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_head
  seed: 1
  index: 0
  pose: hands_on_head
  jitter_deg: 10.0
nodes:
- {id: 0, label: LOWARM_A, length: 0.07559561919944624, volume: 0.03943889541715628,
  height: 0.9292328042328043}
- {id: 1, label: ARM_A, length: 0.02638387280043777, volume: 0.011383666274970622,
  height: 0.8472222222222222}
- {id: 2, label: UNLABELED, length: 0.026348346680930355, volume: 0.001836075205640423,
  height: 0.8842592592592593}
- {id: 3, label: UNLABELED, length: 0.01471940635321834, volume: 0.0022032902467685076,
  height: 0.8597883597883598}
- {id: 4, label: ARM_B, length: 0.04849914541307428, volume: 0.05016157461809635,
  height: 0.8111111111111111}
- {id: 5, label: BODY, length: 0.044643784968416755, volume: 0.011457109283196239,
  height: 0.871252204585538}
- {id: 6, label: LOWBODY, length: 0.02132449280020379, volume: 0.015863689776733254,
  height: 0.807936507936508}
- {id: 7, label: LOWBODY, length: 0.01545798365443319, volume: 0.017479435957696826,
  height: 0.7569444444444444}
- {id: 8, label: HEAD, length: 0.04032270540323924, volume: 0.03495887191539365, height: 0.886904761904762}
- {id: 9, label: HEAD_UPARM, length: 0.19654899272211954, volume: 0.16252937720329025,
  height: 0.9005102040816324}
- {id: 10, label: LOWBODY, length: 0.06947702460894742, volume: 0.198810223266745,
  height: 0.6423902894491128}
- {id: 11, label: LEG_B, length: 0.21531702479326212, volume: 0.2306110458284371,
  height: 0.25851521164021163}
- {id: 12, label: LEG_A, length: 0.20536160060227102, volume: 0.22326674500587543,
  height: 0.26794340924775706}
edges:
- [0, 1]
- [0, 2]
- [0, 8]
- [0, 9]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 6]
- [4, 7]
- [5, 6]
- [5, 8]
- [6, 7]
- [6, 8]
- [7, 9]
- [7, 10]
- [8, 9]
- [9, 10]
- [10, 11]
- [10, 12]
- [11, 12]
