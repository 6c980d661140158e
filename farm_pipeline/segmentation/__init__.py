"""Paper sec. 4: region proposals (SAM or classical), features f, classifier c (eq. 1), layers."""
