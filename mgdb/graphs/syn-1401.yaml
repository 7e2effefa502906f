id: syn-1401
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.16539271912057638, volume: 0.10629183400267736,
  height: 0.7210184182015167}
- {id: 1, label: LEG_B, length: 0.25260146373212605, volume: 0.23199464524765728,
  height: 0.24759669125866307}
- {id: 2, label: BODY, length: 0.08448732893455095, volume: 0.20334672021419006, height: 0.6340789837061586}
- {id: 3, label: HEAD, length: 0.08471344258594118, volume: 0.11231593038821953, height: 0.8864954432477217}
- {id: 4, label: LEG_A, length: 0.24741232650622902, volume: 0.2435073627844712, height: 0.2856380708493385}
- {id: 5, label: ARM_A, length: 0.16539271912057638, volume: 0.10254350736278446,
  height: 0.7221018418201516}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
