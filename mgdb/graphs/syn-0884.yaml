id: syn-0884
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG/c0
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_l~1-2
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: knee_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.19906353908170282, volume: 0.09477585598305682,
  height: 0.671830985915493}
- {id: 1, label: BODY, length: 0.07019023765077483, volume: 0.15416519590540065, height: 0.6842723004694837}
- {id: 2, label: HEAD, length: 0.08771038513358774, volume: 0.12627956230144724, height: 0.8934859154929576}
- {id: 3, label: ARM_A, length: 0.1735993118617685, volume: 0.11057183198023297, height: 0.8544600938967135}
- {id: 4, label: BODY_LEGS, length: 0.25962656835007664, volume: 0.3058595128838687,
  height: 0.28995713410900176}
- {id: 5, label: LEG_A, length: 0.2098099579220893, volume: 0.20834804094599363, height: 0.4483568075117371}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [4, 5]
