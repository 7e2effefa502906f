id: syn-1703
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: pose
  name: hands_clasped
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_clasped
nodes:
- {id: 0, label: ARM_C, length: 0.27776817014252075, volume: 0.2076398362892224, height: 0.7883297258297257}
- {id: 1, label: LEG_B, length: 0.2435060365106978, volume: 0.2394724874943156, height: 0.26785714285714285}
- {id: 2, label: LOWBODY, length: 0.044096685885081664, volume: 0.04420190995907231,
  height: 0.6883116883116883}
- {id: 3, label: BODY, length: 0.044069544015597255, volume: 0.0284674852205548, height: 0.8374218374218376}
- {id: 4, label: LOWBODY, length: 0.04238272368557266, volume: 0.09722601182355615,
  height: 0.6298701298701298}
- {id: 5, label: LOWBODY, length: 0.03679349885649693, volume: 0.03565256934970441,
  height: 0.7359307359307359}
- {id: 6, label: HEAD, length: 0.06827609714078516, volume: 0.11696225557071396, height: 0.9076479076479075}
- {id: 7, label: LEG_A, length: 0.24310724376324785, volume: 0.23037744429286042,
  height: 0.26785714285714285}
edges:
- [0, 3]
- [0, 5]
- [0, 6]
- [1, 4]
- [1, 7]
- [2, 4]
- [2, 5]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 6]
