"""A scene in the table: a file name, a one-line description, the GL feature it shows and its builder."""
from sglib.gltf import Document


class Spec:
    def __init__(self, name, description, feature, build, notes=None):
        self.NAME, self.DESCRIPTION, self.FEATURE, self.NOTES = name, description, feature, notes
        self._build = build

    def build(self):
        doc = Document(self.NAME, self.DESCRIPTION)
        self._build(doc, self)
        return doc
