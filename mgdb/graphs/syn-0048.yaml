id: syn-0048
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_l~1-1
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: walk_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.13050743080245986, volume: 0.09518732866280842,
  height: 0.7086267605633806}
- {id: 1, label: HEAD, length: 0.09389018131886263, volume: 0.13554675601583918, height: 0.893705985915493}
- {id: 2, label: LEG_B, length: 0.25754670109828876, volume: 0.22540359427353032,
  height: 0.2620892018779343}
- {id: 3, label: BODY, length: 0.09728211331125945, volume: 0.21063052086506248, height: 0.6554430751173709}
- {id: 4, label: ARM_A, length: 0.16478782930915348, volume: 0.09442583003350595,
  height: 0.6959154929577465}
- {id: 5, label: LEG_A, length: 0.25598574415997594, volume: 0.23880597014925373,
  height: 0.2622705932565087}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
