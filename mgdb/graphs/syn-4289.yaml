id: syn-4289
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_06:150
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_06.bvh
  frame: 150
nodes:
- {id: 0, label: ARM_B, length: 0.17969148040573746, volume: 0.09890520029858173,
  height: 0.7442129629629629}
- {id: 1, label: LEG_B, length: 0.15065167412047079, volume: 0.07613834287136104,
  height: 0.18055555555555558}
- {id: 2, label: HEAD, length: 0.09104346214696608, volume: 0.13473500870863397, height: 0.9166666666666666}
- {id: 3, label: UNLABELED, length: 0.01470655872247827, volume: 0.004976362279173924,
  height: 0.8194444444444444}
- {id: 4, label: LEG_A, length: 0.14734645047177453, volume: 0.08036825080865886,
  height: 0.18055555555555558}
- {id: 5, label: BODY_LEGS, length: 0.23192873563589714, volume: 0.48830554864394127,
  height: 0.5694444444444444}
- {id: 6, label: LEG_A, length: 0.03841900863054379, volume: 0.02488181139586962,
  height: 0.011574074074074077}
- {id: 7, label: ARM_A, length: 0.14621262986613204, volume: 0.09168947499377954,
  height: 0.7533068783068784}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [5, 7]
