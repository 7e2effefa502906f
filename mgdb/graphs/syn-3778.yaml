id: syn-3778
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:870
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 870
nodes:
- {id: 0, label: ARM_B, length: 0.12840426978585615, volume: 0.09391483339765855,
  height: 0.6790606653620355}
- {id: 1, label: HEAD, length: 0.09696098035891579, volume: 0.13971439598610574, height: 0.8904109589041096}
- {id: 2, label: LEG_B, length: 0.2562414609382942, volume: 0.23903254856554737, height: 0.2552926525529265}
- {id: 3, label: BODY, length: 0.015470634894662034, volume: 0.010292036536729705,
  height: 0.7656012176560122}
- {id: 4, label: LOWBODY, length: 0.07945147400871326, volume: 0.17792358162871477,
  height: 0.6444444444444444}
- {id: 5, label: LEG_A, length: 0.2811537755515668, volume: 0.24019040267592948, height: 0.24419297200714704}
- {id: 6, label: ARM_A, length: 0.14231740446199187, volume: 0.09893220120931429,
  height: 0.6904490106544903}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
