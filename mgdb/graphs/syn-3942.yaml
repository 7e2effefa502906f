id: syn-3942
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3150
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3150
nodes:
- {id: 0, label: LEG_A, length: 0.26736645082656235, volume: 0.26279725916968966,
  height: 0.33181393174380547}
- {id: 1, label: LEG_B, length: 0.22119849144113843, volume: 0.22934300685207581,
  height: 0.47204301075268823}
- {id: 2, label: LOWBODY, length: 0.07228748609696377, volume: 0.1743920462179229,
  height: 0.7790322580645161}
- {id: 3, label: BODY, length: 0.022556341941224238, volume: 0.025258632271933368,
  height: 0.8727598566308243}
- {id: 4, label: ARM_A, length: 0.1688314888573445, volume: 0.10748354158269517, height: 0.7726881720430108}
- {id: 5, label: ARM_B, length: 0.16139827016145364, volume: 0.08155313717586996,
  height: 0.8492632417363599}
- {id: 6, label: HEAD, length: 0.08636147067531308, volume: 0.11917237672981328, height: 0.9549214226633581}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
