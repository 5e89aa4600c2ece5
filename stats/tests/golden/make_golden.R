# Golden values for the regression ANOVA tests, computed by R (an independent implementation of
# least squares) from the paper's Table 6 and from a second, synthetic data set this script makes.
# Run from this folder:  Rscript make_golden.R  (writes synthetic.csv and golden.csv).
# Product terms are separate columns so that drop1() gives Minitab's adjusted SS for every term
# (R's marginality rule would otherwise keep main effects under their interactions).

table6 <- read.csv("../../../../shared/reference/spreading_l27_table6.csv")
table6$absSsk <- abs(table6$Ssk)

# Synthetic data: the L27 factor columns of Table 6 with a known surface plus seeded noise.
set.seed(20261214)
synthetic <- table6[, c("trial", "u_tr", "f_vib", "A_vib", "theta_rel")]
synthetic$y <- with(synthetic, 3 + 40 * u_tr - 0.002 * f_vib + 0.3 * A_vib^2 + 0.05 * theta_rel +
                      0.01 * u_tr * f_vib + rnorm(27, sd = 0.4))
synthetic$y <- signif(synthetic$y, 10)
write.csv(synthetic, "synthetic.csv", row.names = FALSE, quote = FALSE)

out <- data.frame(dataset = character(), response = character(), coded = integer(), kind = character(),
                  name = character(), value = character(), stringsAsFactors = FALSE)
add <- function(dataset, response, coded, kind, name, value) {
  out[nrow(out) + 1, ] <<- list(dataset, response, coded, kind, name, sprintf("%.17g", value))
}

analyse <- function(dataset, data, response, terms, coded) {
  d <- data
  factors <- c("u_tr", "f_vib", "A_vib", "theta_rel")
  if (coded) {
    for (f in factors) {
      lo <- min(d[[f]]); hi <- max(d[[f]])
      d[[f]] <- (d[[f]] - (lo + hi) / 2) / ((hi - lo) / 2)
    }
  }
  columns <- c()
  for (t in terms) {
    parts <- strsplit(t, "\\*")[[1]]
    column <- gsub("\\*", "_x_", t)
    d[[column]] <- Reduce(`*`, lapply(parts, function(p) d[[p]]))
    columns <- c(columns, column)
  }
  fit <- lm(as.formula(paste(response, "~", paste(columns, collapse = " + "))), data = d)
  a <- anova(fit)
  dr <- drop1(fit, test = "F")
  for (i in seq_along(terms)) {
    add(dataset, response, coded, "seq_ss", terms[i], a[i, "Sum Sq"])
    add(dataset, response, coded, "adj_ss", terms[i], dr[columns[i], "Sum of Sq"])
    add(dataset, response, coded, "f", terms[i], dr[columns[i], "F value"])
    add(dataset, response, coded, "p", terms[i], dr[columns[i], "Pr(>F)"])
  }
  co <- coef(fit)
  add(dataset, response, coded, "coef", "(Intercept)", co[1])
  for (i in seq_along(terms)) add(dataset, response, coded, "coef", terms[i], co[columns[i]])
  s <- summary(fit)
  add(dataset, response, coded, "r2", "", s$r.squared)
  add(dataset, response, coded, "r2_adj", "", s$adj.r.squared)
  add(dataset, response, coded, "s", "", s$sigma)
  add(dataset, response, coded, "regression_f", "", s$fstatistic[1])
  add(dataset, response, coded, "regression_p", "",
      pf(s$fstatistic[1], s$fstatistic[2], s$fstatistic[3], lower.tail = FALSE))
  add(dataset, response, coded, "error_ss", "", sum(residuals(fit)^2))
  add(dataset, response, coded, "total_ss", "", sum((d[[response]] - mean(d[[response]]))^2))
  # 95 % intervals at two points (in the factors' own units): of the mean response there
  # (confidence) and of one new run there (prediction), R's predict.lm.
  points <- data.frame(u_tr = c(0.01, 0.05), f_vib = c(2000, 1000), A_vib = c(5, 2.5), theta_rel = c(5, 0))
  labels <- c("A", "B")
  if (coded) {
    for (f in factors) {
      lo <- min(data[[f]]); hi <- max(data[[f]])
      points[[f]] <- (points[[f]] - (lo + hi) / 2) / ((hi - lo) / 2)
    }
  }
  for (t in terms) {
    parts <- strsplit(t, "\\*")[[1]]
    points[[gsub("\\*", "_x_", t)]] <- Reduce(`*`, lapply(parts, function(p) points[[p]]))
  }
  # The residual bootstrap of the terms' sequential contributions (percent): fitted values plus
  # residuals resampled with replacement, scaled by sqrt(n / error dof); each sample's sequential
  # sums of squares are its squared effects on the fit's QR (what anova.lm reports); 20 000
  # samples, so the percentiles' own Monte Carlo error is a few hundredths of a point.
  set.seed(7)
  n <- nrow(d)
  inflation <- sqrt(n / fit$df.residual)
  qr_x <- fit$qr
  shares <- matrix(0, 20000, length(terms))
  for (b in 1:20000) {
    y_star <- fitted(fit) + inflation * sample(residuals(fit), n, replace = TRUE)
    effects <- qr.qty(qr_x, y_star)
    shares[b, ] <- 100 * effects[1 + seq_along(terms)]^2 / sum((y_star - mean(y_star))^2)
  }
  for (i in seq_along(terms)) {
    add(dataset, response, coded, "boot_low", terms[i], quantile(shares[, i], 0.025, type = 1))
    add(dataset, response, coded, "boot_high", terms[i], quantile(shares[, i], 0.975, type = 1))
  }
  pi <- predict(fit, newdata = points, interval = "prediction", level = 0.95)
  ci <- predict(fit, newdata = points, interval = "confidence", level = 0.95)
  for (k in 1:2) {
    add(dataset, response, coded, "pi_low", labels[k], pi[k, "lwr"])
    add(dataset, response, coded, "pi_high", labels[k], pi[k, "upr"])
    add(dataset, response, coded, "ci_low", labels[k], ci[k, "lwr"])
    add(dataset, response, coded, "ci_high", labels[k], ci[k, "upr"])
  }
}

paper_terms <- c("u_tr", "f_vib", "A_vib", "theta_rel", "u_tr*f_vib", "u_tr*A_vib", "u_tr*theta_rel")
skew_terms <- c("u_tr", "f_vib", "A_vib", "theta_rel", "u_tr*f_vib", "u_tr*A_vib", "A_vib*theta_rel")
for (coded in c(0, 1)) {
  for (r in c("absLTD", "SCR", "Sq")) analyse("table6", table6, r, paper_terms, coded)
  for (r in c("absSsk", "Sku")) analyse("table6", table6, r, skew_terms, coded)
  analyse("synthetic", synthetic, "y", c("u_tr", "f_vib", "A_vib", "theta_rel", "u_tr*f_vib", "f_vib*A_vib"), coded)
}

# Upper tails of F far below the double epsilon.
tails <- list(c(5, 1, 19), c(1e3, 3, 19), c(1e6, 1, 19), c(1e8, 2, 10), c(4e7, 7, 30), c(1e30, 1, 5), c(1800, 20, 300), c(2000, 20, 300))
for (t in tails) add("f_tail", "", 0, "p", sprintf("%.17g %g %g", t[1], t[2], t[3]),
                     pf(t[1], t[2], t[3], lower.tail = FALSE))
write.csv(out, "golden.csv", row.names = FALSE, quote = FALSE)
