"""Small node scripts the inspection tests run as real processes."""
