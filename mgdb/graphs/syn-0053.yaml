id: syn-0053
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_l~1-0
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: knee_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.10865024221326836, volume: 0.10820081072653569,
  height: 0.7257096868598186}
- {id: 1, label: LOWARM_A, length: 0.05689098309747537, volume: 0.02619270346117867,
  height: 0.5303482587064676}
- {id: 2, label: LOWBODY, length: 0.04503163175041125, volume: 0.03679451200498909,
  height: 0.5650319829424306}
- {id: 3, label: LEG_B, length: 0.2082520785136517, volume: 0.14250077954474585, height: 0.20048406615570805}
- {id: 4, label: LEG_A, length: 0.027818925738020726, volume: 0.047864047396320546,
  height: 0.49452736318407964}
- {id: 5, label: HEAD, length: 0.07318713852131499, volume: 0.10586217648893047, height: 0.9169776119402986}
- {id: 6, label: BODY, length: 0.07767309759116965, volume: 0.1799189273464297, height: 0.7020729684908791}
- {id: 7, label: LOWBODY, length: 0.023559411905261403, volume: 0.030558154038041782,
  height: 0.5597014925373134}
- {id: 8, label: ARM_A, length: 0.16125155676670916, volume: 0.07920174618023075,
  height: 0.8468714121699198}
- {id: 9, label: LEG_A, length: 0.21768493390271748, volume: 0.24290614281259745,
  height: 0.4680650800053786}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [0, 6]
- [0, 8]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 7]
- [3, 4]
- [4, 7]
- [5, 6]
- [5, 8]
- [6, 7]
- [6, 8]
- [6, 9]
- [7, 9]
