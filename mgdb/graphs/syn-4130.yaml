id: syn-4130
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 05_03:330
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_03.bvh
  frame: 330
nodes:
- {id: 0, label: ARM_A, length: 0.11505462541115831, volume: 0.07075347860330797,
  height: 0.8649654439128123}
- {id: 1, label: BODY, length: 0.02514809959712516, volume: 0.030060383302704125,
  height: 0.8396464646464646}
- {id: 2, label: LEG_A, length: 0.24296208294416827, volume: 0.23890784982935154,
  height: 0.28210678210678203}
- {id: 3, label: LOWBODY, length: 0.07355493066581804, volume: 0.17471777369388292,
  height: 0.6904761904761904}
- {id: 4, label: HEAD, length: 0.06864537777098693, volume: 0.11275925439747966, height: 0.9541245791245788}
- {id: 5, label: LOWBODY, length: 0.06579002149692127, volume: 0.03583617747440273,
  height: 0.7768595041322314}
- {id: 6, label: UNLABELED, length: 0.03874460940149789, volume: 0.008926227356261487,
  height: 0.7900432900432902}
- {id: 7, label: LEG_B, length: 0.23420233889336028, volume: 0.23930165397742192,
  height: 0.3239148239148239}
- {id: 8, label: ARM_B, length: 0.10308326017176646, volume: 0.07954843791021265,
  height: 0.837121212121212}
- {id: 9, label: UNLABELED, length: 0.032814653647197406, volume: 0.009188763454975058,
  height: 0.7954545454545454}
edges:
- [0, 1]
- [0, 4]
- [0, 6]
- [0, 9]
- [1, 3]
- [1, 4]
- [1, 5]
- [1, 8]
- [2, 3]
- [2, 7]
- [3, 5]
- [3, 7]
- [3, 8]
- [5, 8]
- [5, 9]
- [6, 9]
- [8, 9]
