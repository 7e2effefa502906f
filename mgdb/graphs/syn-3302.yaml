id: syn-3302
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.17250503531624198, volume: 0.11162762248455563,
  height: 0.7653279785809906}
- {id: 1, label: LEG_B, length: 0.2679323619958086, volume: 0.2727995596060921, height: 0.2725517454433117}
- {id: 2, label: LOWBODY, length: 0.07396904557051823, volume: 0.15389320447733806,
  height: 0.6746987951807228}
- {id: 3, label: BODY, length: 0.01711490647988201, volume: 0.01547495259648908, height: 0.783132530120482}
- {id: 4, label: HEAD, length: 0.08624105018696816, volume: 0.12214814361734665, height: 0.9031419796834397}
- {id: 5, label: LEG_A, length: 0.22186590464253492, volume: 0.22839317389442781,
  height: 0.4576400841461082}
- {id: 6, label: ARM_A, length: 0.16037169580804625, volume: 0.09566334332375069,
  height: 0.7647733792312105}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
