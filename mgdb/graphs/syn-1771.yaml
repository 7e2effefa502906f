id: syn-1771
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_hips~1-0
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_hips
  seed: 1
  index: 0
  pose: hands_on_hips
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1819629964663493, volume: 0.17414490621552042, height: 0.7698636262016545}
- {id: 1, label: LEG_B, length: 0.23483739107181567, volume: 0.19906215520411918,
  height: 0.31878225877001143}
- {id: 2, label: LOWBODY, length: 0.06133409953996393, volume: 0.10877160720853257,
  height: 0.7518443997317236}
- {id: 3, label: BODY, length: 0.02500925956224291, volume: 0.03760573740345716, height: 0.8591549295774649}
- {id: 4, label: LEG_A, length: 0.2466745621830616, volume: 0.21800294225818317, height: 0.30520623742454733}
- {id: 5, label: HEAD, length: 0.06202558522163842, volume: 0.10923133504965063, height: 0.9581732821169441}
- {id: 6, label: ARM_A, length: 0.18815610595492804, volume: 0.153181316660537, height: 0.8183414210754726}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 6]
