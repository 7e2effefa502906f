"""mgdb_tools: author, review and maintain a Model Graph Database (MGDB).

The command line is ``mgdb`` (:mod:`mgdb_tools.cli`); the on-disk format is
:mod:`volcap.mgdb.database`, and the database lock is :mod:`volcap.mgdb.lock`.
Modules: :mod:`~mgdb_tools.generate` (entries from synthetic poses, paper section
2.3.2b: CAD bodies carved and thinned by the same code as a capture, labelled from
ground truth by :mod:`volcap.mgdb.autolabel`), :mod:`~mgdb_tools.queue` (captured
graphs awaiting labels), :mod:`~mgdb_tools.review` (the Textual review app and its
decision journal), :mod:`~mgdb_tools.textview` (graphs as text and PNG).

Dependencies run one way: mgdb_tools imports volcap and synth; neither imports it.
"""
